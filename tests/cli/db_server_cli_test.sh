#!/usr/bin/env bash
# db_server_cli_test.sh CASE CLI WORKDIR: exorehab-cli on a PostgreSQL server of the test's
# own (initdb and pg_ctl in WORKDIR's socket folder, as `nobody` when run as root), reached
# by a postgresql:// URI on --db. Exit 77 (skipped, said why) without the server programs.
set -uo pipefail
case_name=$1
cli=$2
work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1

bindir=${EXOREHAB_PG_BINDIR:-/usr/lib/postgresql/15/bin}
if [[ ! -x $bindir/initdb || ! -x $bindir/pg_ctl ]]; then
    echo "SKIP: no PostgreSQL server programs in $bindir (Debian's postgresql package)"
    exit 77
fi
as=()
sock=$(mktemp -d /tmp/exorehab-pgcli-XXXXXX) || exit 1
if [[ $(id -u) == 0 ]]; then
    as=(/usr/sbin/runuser -u nobody --)
    chown nobody: "$sock" || exit 1
fi
stop() {
    "${as[@]}" "$bindir/pg_ctl" stop -w -m immediate -D "$sock/data" >/dev/null 2>&1
    rm -rf "$sock"
}
trap stop EXIT
"${as[@]}" env LC_ALL=C "$bindir/initdb" -D "$sock/data" -U exorehab -A trust -E UTF8 \
    --locale=C --no-sync --no-instructions >initdb.log 2>&1 || { cat initdb.log; exit 1; }
"${as[@]}" "$bindir/pg_ctl" start -w -D "$sock/data" -l "$sock/server.log" \
    -o "-k $sock -c listen_addresses='' -c fsync=off" >pg_ctl.log 2>&1 ||
    { cat pg_ctl.log "$sock/server.log"; exit 1; }
"$bindir/psql" -qX "postgresql:///postgres?host=$sock&user=exorehab" \
    -c "CREATE DATABASE clinic" >/dev/null || exit 1
db="postgresql:///clinic?host=$sock&user=exorehab"

fail() { echo "FAIL: $*"; exit 1; }
# Until `session list` shows a running session (at most 10 s); its list in list.txt.
wait_for_a_running_session() {
    for _ in $(seq 1 200); do
        "$cli" session list --db "$db" --json >list.txt 2>/dev/null
        grep -q '"status": "running"' list.txt && return 0
        sleep 0.05
    done
}
run() { "$cli" "$@" --db "$db" >out.txt 2>err.txt || fail "'$*' failed: $(cat err.txt)"; }
# lenient.yaml: timing limits a loaded build machine will not trip. The paced sessions of the
# cases that use it test the records, not the machine's timing (`cli.run_stall` does that).
write_lenient_config() {
    printf 'safety:\n  watchdog_timeout: 5\n  max_control_gap: 1.0\n  max_missed_share: 0.9\n' \
        >lenient.yaml
}
expect_error() {
    local needle=$1
    shift
    if "$cli" "$@" >out.txt 2>err.txt; then fail "'$*' exited 0"; fi
    grep -qF -- "$needle" err.txt || fail "'$*' did not say '$needle'; stderr: $(cat err.txt)"
}

case $case_name in
db_server_subjects_sessions)
    run db init
    grep -q "schema version 15 (created)" out.txt || fail "db init: $(cat out.txt)"
    run db init
    grep -q "schema version 15 (up to date)" out.txt || fail "db init again: $(cat out.txt)"
    run subject add --code S2 --sex M --birth-year 1980 --mass 95 --height 1.88
    expect_error "already exists" subject add --db "$db" --code S2 --sex F --birth-year 1990 \
        --mass 60 --height 1.6
    run subject list
    grep -q "^S2 " out.txt || fail "subject list: $(cat out.txt)"
    run session run --subject S2 --exercise paper --duration 2
    run session list --json
    grep -q '"status": "completed"' out.txt || fail "not completed: $(cat out.txt)"
    run session show --id 1 --json
    samples=$(grep -o '"samples": *[0-9]*' out.txt | head -1 | sed 's/.*: *//')
    [ "${samples:-0}" -gt 2000 ] || fail "session show: ${samples:-no} samples"
    run session export --id 1 --csv session.csv
    # The whole log came back from the server: a CSV row per sample, after two header lines.
    [ "$(($(wc -l <session.csv) - 2))" -eq "$samples" ] || fail "CSV rows != $samples samples"
    run audit verify
    grep -q "the chain and its head hold" out.txt || fail "audit verify: $(cat out.txt)"
    ;;
db_server_assess_rescue_compact)
    run subject add --code S2 --sex M --birth-year 1980 --mass 95 --height 1.88
    # The assessment: its segments and the impedance fitted from its log, stored on the server.
    run session assess --subject S2
    grep -q ": completed:" out.txt || fail "assess did not complete: $(cat out.txt)"
    grep -q "stored with the session" out.txt || fail "assess stored nothing: $(cat out.txt)"
    assessed=$(grep "  shoulder:" out.txt)
    [ -n "$assessed" ] || fail "no shoulder fit: $(cat out.txt)"
    run session estimate --id 1
    [ "$(grep "  shoulder:" out.txt)" = "$assessed" ] ||
        fail "the fit read back differs: $(grep "  shoulder:" out.txt) vs $assessed"
    # A rescue file (a station's database removed mid-session) imported into the server.
    lite=station.sqlite
    write_lenient_config
    "$cli" subject add --db $lite --code S2 --sex M --birth-year 1980 --mass 95 --height 1.88 \
        >/dev/null 2>&1 || fail "subject add on the file"
    "$cli" session run --db $lite --subject S2 --exercise paper --realtime --duration 20 \
        --config lenient.yaml >run.txt 2>run.err &
    pid=$!
    sleep 3
    rm -f $lite $lite-wal $lite-shm
    wait $pid && fail "session run exited 0 after its file was removed"
    rescue=$(ls $lite.rescue-*.sqlite) || fail "no rescue file: $(ls)"
    run db import-rescue "$rescue"
    grep -q "as session 2: ended_early" out.txt || fail "import: $(cat out.txt)"
    grep -q "learned weights stored as version" out.txt || fail "weights: $(cat out.txt)"
    run session show --id 2 --json
    samples=$(grep -o '"samples": *[0-9]*' out.txt | head -1 | sed 's/.*: *//')
    [ "${samples:-0}" -gt 1000 ] || fail "imported session has ${samples:-no} samples"
    run session export --id 2 --csv before.csv
    run db compact --batch 7
    grep -q "0 chunks of older layouts to rewrite in layout 3" out.txt || fail "compact: $(cat out.txt)"
    run session export --id 2 --csv after.csv
    cmp -s before.csv after.csv || fail "the export changed"
    run audit verify
    grep -q "the chain and its head hold" out.txt || fail "audit verify: $(cat out.txt)"
    ;;
db_server_dump_restore)
    # The server backed up as the README says (pg_dump) and restored into a new server
    # (pg_restore): its chain verifies there, against the head seen before the dump, and its
    # sessions export the same CSVs.
    run subject add --code S2 --sex M --birth-year 1980 --mass 95 --height 1.88
    run session run --subject S2 --exercise paper --duration 2
    run session run --subject S2 --exercise paper --duration 2 --reuse-weights
    run session export --id 1 --csv before-1.csv
    run session export --id 2 --csv before-2.csv
    run audit verify
    grep "^audit head: row " out.txt >witness.txt || fail "no head: $(cat out.txt)"
    expect_error "backed up with its own tools (pg_dump" db backup --db "$db" --to copy.sqlite
    [ -e copy.sqlite ] && fail "db backup on a server left a file"
    "$bindir/pg_dump" -Fc -f clinic.dump "$db" 2>dump.err || fail "pg_dump: $(cat dump.err)"
    sock2=$(mktemp -d /tmp/exorehab-pgcli-XXXXXX) || exit 1
    [[ $(id -u) == 0 ]] && chown nobody: "$sock2"
    stop_both() {
        "${as[@]}" "$bindir/pg_ctl" stop -w -m immediate -D "$sock2/data" >/dev/null 2>&1
        rm -rf "$sock2"
        stop
    }
    trap stop_both EXIT
    "${as[@]}" env LC_ALL=C "$bindir/initdb" -D "$sock2/data" -U exorehab -A trust -E UTF8 \
        --locale=C --no-sync --no-instructions >initdb2.log 2>&1 || fail "$(cat initdb2.log)"
    "${as[@]}" "$bindir/pg_ctl" start -w -D "$sock2/data" -l "$sock2/server.log" \
        -o "-k $sock2 -c listen_addresses='' -c fsync=off" >pg_ctl2.log 2>&1 ||
        fail "$(cat pg_ctl2.log "$sock2/server.log")"
    "$bindir/psql" -qX "postgresql:///postgres?host=$sock2&user=exorehab" \
        -c "CREATE DATABASE clinic" >/dev/null || fail "CREATE DATABASE on the new server"
    restored="postgresql:///clinic?host=$sock2&user=exorehab"
    "$bindir/pg_restore" --exit-on-error -d "$restored" clinic.dump 2>restore.err ||
        fail "pg_restore: $(cat restore.err)"
    db=$restored
    run audit verify --against witness.txt
    grep -q "1 heads witnessed in witness.txt: each is in the chain" out.txt ||
        fail "the restored chain: $(cat out.txt)"
    run db init
    grep -q "schema version 15 (up to date)" out.txt || fail "db init: $(cat out.txt)"
    run session export --id 1 --csv after-1.csv
    run session export --id 2 --csv after-2.csv
    cmp -s before-1.csv after-1.csv || fail "session 1 exports differently after the restore"
    cmp -s before-2.csv after-2.csv || fail "session 2 exports differently after the restore"
    # The restored server goes on: a new session there, and the chain still holds.
    run session run --subject S2 --exercise paper --duration 1 --reuse-weights
    run audit verify --against witness.txt
    ;;
db_server_bad_uris)
    expect_error "malformed" db init --db "postgresql://clinic-db/exorehab?nosuch=1"
    expect_error "expected postgresql://" db init --db "postgresql://clinic-db/exorehab?nosuch=1"
    expect_error ".pgpass" db init --db "postgresql://station:pw-in-uri@clinic-db/exorehab"
    grep -q "pw-in-uri" err.txt && fail "the password was repeated: $(cat err.txt)"
    expect_error "cannot connect to the database server" db init \
        --db "postgresql:///clinic?host=$sock/nothing-here&user=exorehab"
    expect_error "check that the server runs" db init \
        --db "postgresql:///clinic?host=$sock/nothing-here&user=exorehab"
    ;;
db_server_two_stations)
    # Two stations (two processes, named by EXOREHAB_STATION) on one server: one subject in
    # one session at a time, their sessions and audit rows interleaved in one chain.
    run db init
    EXOREHAB_STATION=room-1 run subject add --code P-014 --sex M --birth-year 1980 --mass 95 \
        --height 1.88
    EXOREHAB_STATION=room-2 run subject add --code P-020 --sex F --birth-year 1990 --mass 60 \
        --height 1.65
    write_lenient_config  # two paced sessions at once on two cores
    EXOREHAB_STATION=room-1 "$cli" session run --db "$db" --subject P-014 --exercise paper \
        --realtime --duration 6 --config lenient.yaml >room1.txt 2>room1.err &
    room1=$!
    wait_for_a_running_session
    grep -q '"status": "running"' list.txt || fail "room-1's session never ran: $(cat room1.err)"
    EXOREHAB_STATION=room-2 expect_error "subject P-014 is in a session on station 'room-1' since" \
        session run --db "$db" --subject P-014 --exercise paper --duration 1
    grep -q "P-014" list.txt || fail "list: $(cat list.txt)"
    EXOREHAB_STATION=room-2 run session run --subject P-020 --exercise paper --duration 2
    wait $room1 || fail "room-1's session failed: $(cat room1.err)"
    run session show --id 1 --json
    grep -q '"station": "room-1"' out.txt || fail "session 1's station: $(grep station out.txt)"
    run audit list --json
    grep -q '"station": "room-2"' out.txt || fail "no audit row of room-2"
    grep -q '"clock": "server"' out.txt || fail "rows not timed by the server's clock"
    run audit verify
    grep -q "the chain and its head hold" out.txt || fail "audit verify: $(cat out.txt)"
    # A superuser can get past the triggers; the chain names the row it edited.
    "$bindir/psql" -qX "$db" -c "ALTER TABLE audit DISABLE TRIGGER audit_append_only_update" \
        -c "UPDATE audit SET changes = '{\"x\": 1}' WHERE id = 2" >/dev/null ||
        fail "the superuser's edit"
    expect_error "row 2: its content does not match its hash" audit verify --db "$db"
    ;;
# verifies: RC-65
db_server_lost_mid_session)
    # The server stopped (pg_ctl stop -m immediate) while a paced session runs: the session
    # goes on, recorded on the station (a rescue file in its data folder). The server comes
    # back before the end: the station takes the session's lock again and, at the end, brings
    # the rest of the log, the end and the learned weights into the same row, by itself.
    # Then a server that is still away at the end: the rescue waits, and the next session (or
    # `db import-rescue --db`) brings it in.
    export XDG_DATA_HOME=$work/data
    pg_start() {
        "${as[@]}" "$bindir/pg_ctl" start -w -D "$sock/data" -l "$sock/server.log" \
            -o "-k $sock -c listen_addresses='' -c fsync=off" >pg_ctl.log 2>&1 ||
            fail "pg_ctl start: $(cat pg_ctl.log)"
    }
    pg_stop() {
        "${as[@]}" "$bindir/pg_ctl" stop -w -m immediate -D "$sock/data" >/dev/null 2>&1 ||
            fail "pg_ctl stop"
    }
    run subject add --code S2 --sex M --birth-year 1980 --mass 95 --height 1.88
    write_lenient_config
    "$cli" session run --db "$db" --subject S2 --exercise paper --realtime --duration 12 \
        --config lenient.yaml >run.txt 2>run.err &
    pid=$!
    wait_for_a_running_session
    sleep 2
    pg_stop
    sleep 3
    pg_start
    # Its lock, taken again within 2 s of the server's return: another station is refused.
    sleep 3
    "$cli" subject add --db "$db" --code S3 --sex F --birth-year 1990 --mass 60 --height 1.6 \
        >/dev/null 2>&1 || fail "subject add after the restart"
    wait $pid || fail "session run failed although it went on: $(cat run.txt run.err)"
    grep -q "the clinic server went away at t = " run.txt || fail "no loss said: $(cat run.txt)"
    grep -q "the session's locks were taken again" run.txt || fail "lock: $(cat run.txt)"
    grep -q "brought into the server from the rescue file: session 1 closed" run.txt ||
        fail "not imported by itself: $(cat run.txt)"
    grep -q "learned weights saved as version 1 (from the rescue file)" run.txt ||
        fail "weights: $(cat run.txt)"
    [ -z "$(ls "$XDG_DATA_HOME"/exorehab/rescue/*.sqlite* 2>/dev/null)" ] ||
        fail "a rescue file left pending: $(ls "$XDG_DATA_HOME"/exorehab/rescue)"
    ls "$XDG_DATA_HOME"/exorehab/rescue/imported/*.rescue-1-*.sqlite >/dev/null ||
        fail "the imported rescue was not kept aside"
    run session list --json
    [ "$(grep -c '"id":' out.txt)" -eq 1 ] || fail "a second session row: $(cat out.txt)"
    grep -q '"status": "completed"' out.txt || fail "not completed: $(cat out.txt)"
    # Nothing lost: every cycle of the session, once (the server's chunks and the rescue's).
    run session show --id 1 --json
    field() { grep -o "\"$1\": *[0-9]*" out.txt | head -1 | sed 's/.*: *//'; }
    samples=$(field samples) first=$(field first_cycle) last=$(field last_cycle)
    [ "${samples:-0}" -ge 12000 ] || fail "only ${samples:-no} samples: $(cat out.txt)"
    [ $((last - first + 1)) -eq "$samples" ] ||
        fail "cycles $first..$last in $samples samples: a gap or a repeat"
    run audit verify
    grep -q "the chain and its head hold" out.txt || fail "audit verify: $(cat out.txt)"

    # The server still away at the end: the session completes on the station, and says where.
    "$cli" session run --db "$db" --subject S3 --exercise paper --realtime --duration 6 \
        --config lenient.yaml >run2.txt 2>run2.err &
    pid=$!
    wait_for_a_running_session
    sleep 1
    pg_stop
    wait $pid && fail "session run exited 0 with its record not on the server"
    grep -q "is not yet on the server: it waits in the rescue file" run2.err ||
        fail "not said: $(cat run2.txt run2.err)"
    # Its id: a server restarted after a crash skips some of a sequence's numbers.
    id=$(sed -n 's/.*session \([0-9]*\) is not yet on the server.*/\1/p' run2.err)
    ls "$XDG_DATA_HOME"/exorehab/rescue/*.rescue-"$id"-*.sqlite >/dev/null || fail "no rescue file"
    pg_start
    run db import-rescue
    grep -q "session $id of subject S3 (paper) closed in" out.txt || fail "import: $(cat out.txt)"
    run db import-rescue
    grep -q "no rescue file of" out.txt || fail "imported twice: $(cat out.txt)"
    run session show --id "$id" --json
    grep -q '"status": "completed"' out.txt || fail "session $id: $(cat out.txt)"
    run audit verify
    grep -q "the chain and its head hold" out.txt || fail "audit verify: $(cat out.txt)"
    ;;
db_server_copy)
    # A station's file moved into the server (db copy): its subject merged with the server's
    # identical one, its session with the same log, its audit rows re-chained on the server
    # with the verdict row; an administrator's, once the server has accounts.
    lite=station.sqlite
    "$cli" subject add --db $lite --code S2 --sex M --birth-year 1980 --mass 95 --height 1.88 \
        >/dev/null 2>&1 || fail "subject add on the file"
    "$cli" session run --db $lite --subject S2 --exercise paper --duration 2 >/dev/null 2>&1 ||
        fail "session run on the file"
    "$cli" session export --db $lite --id 1 --csv before.csv >/dev/null 2>&1 ||
        fail "export on the file"
    run subject add --code S2 --sex M --birth-year 1980 --mass 95 --height 1.88
    printf 'clinic-admin-pw\n' >admin.pw
    "$cli" user add --db "$db" --name root --role admin --display-name Root \
        --new-password-fd 4 4<admin.pw >/dev/null 2>err.txt || fail "user add: $(cat err.txt)"
    expect_error "has accounts" db copy --from $lite --to "$db"
    expect_error "not an ExoRehab database" db copy --from admin.pw --to "$db"
    expect_error "give the server's postgresql://" db copy --from $lite --to other.sqlite
    [ -e other.sqlite ] && fail "db copy to a file made it"
    "$cli" db copy --from $lite --to "$db" --user root --password-fd 3 3<admin.pw >out.txt \
        2>err.txt || fail "db copy: $(cat err.txt)"
    grep -q "merged subject: 1" out.txt || fail "S2 not merged: $(cat out.txt)"
    grep -q "  session: 1" out.txt || fail "no session copied: $(cat out.txt)"
    grep -q "the file's audit chain: holds" out.txt || fail "verdict: $(cat out.txt)"
    cp out.txt copy.txt
    expect_error "was already copied" db copy --from $lite --to "$db" --user root \
        --password-fd 3 3<admin.pw
    as_root=(--user root --password-fd 3)
    "$cli" session export --db "$db" --id 1 --csv after.csv "${as_root[@]}" 3<admin.pw \
        >/dev/null 2>err.txt || fail "export on the server: $(cat err.txt)"
    cmp -s before.csv after.csv || fail "the session exports differently on the server"
    "$cli" audit verify --db "$db" "${as_root[@]}" 3<admin.pw >out.txt 2>err.txt ||
        fail "audit verify: $(cat err.txt)"
    grep -q "the chain and its head hold" out.txt || fail "audit verify: $(cat out.txt)"
    "$cli" audit list --db "$db" --json --as root --password-fd 3 3<admin.pw >out.txt \
        2>err.txt || fail "audit list: $(cat err.txt)"
    grep -q '"action": "database.copy"' out.txt || fail "no database.copy row"
    grep -q '"action": "session.start"' out.txt || fail "the file's session.start not copied"
    # Another station's S2 with another birth year: refused, nothing written.
    other=other-station.sqlite
    "$cli" subject add --db $other --code S2 --sex M --birth-year 1981 --mass 95 \
        --height 1.88 >/dev/null 2>&1 || fail "subject add on the other file"
    expect_error "birth_year: 1981 in the file, 1980 on the server" db copy --from $other \
        --to "$db" --user root --password-fd 3 3<admin.pw
    ;;
*)
    fail "unknown case $case_name"
    ;;
esac
echo "ok: $case_name"
