#!/usr/bin/env bash
# db_cli_test.sh CASE CLI WORKDIR: one end-to-end check of the database commands.
set -uo pipefail
case_name=$1
cli=$2
work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
db=clinic.sqlite

fail() { echo "FAIL: $*"; exit 1; }
run() { "$cli" "$@" --db "$db" >out.txt 2>err.txt || fail "'$*' failed: $(cat err.txt)"; }
expect_error() {
    local needle=$1
    shift
    if "$cli" "$@" >out.txt 2>err.txt; then fail "'$*' exited 0"; fi
    grep -qF -- "$needle" err.txt || fail "'$*' did not say '$needle'; stderr: $(cat err.txt)"
}
# json_number KEY FILE: the first number after "KEY": in FILE.
json_number() { grep -o "\"$1\": *[-0-9.e+]*" "$2" | head -1 | sed 's/.*: *//'; }
# lenient.yaml: timing limits a loaded build machine will not trip. The paced sessions of the
# cases that use it test the records, not the machine's timing (`cli.run_stall` does that).
write_lenient_config() {
    printf 'safety:\n  watchdog_timeout: 5\n  max_control_gap: 1.0\n  max_missed_share: 0.9\n' \
        >lenient.yaml
}
add_s2() { run subject add --code S2 --sex M --birth-year 1980 --mass 95 --height 1.88; }

case $case_name in
db_subjects_exercises)
    run db init
    grep -q "schema version" out.txt || fail "db init: $(cat out.txt)"
    add_s2
    expect_error "already exists" subject add --db $db --code S2 --sex F --birth-year 1990 --mass 60 --height 1.6
    expect_error "pseudonymous code" subject add --db $db --code "Ann Smith" --sex F --birth-year 1990 --mass 60 --height 1.6
    expect_error "--sex" subject add --db $db --code S3 --sex X --birth-year 1990 --mass 60 --height 1.6
    expect_error "birth year 1850" subject add --db $db --code S3 --sex F --birth-year 1850 --mass 60 --height 1.6
    expect_error "device's range" subject add --db $db --code S3 --sex F --birth-year 1990 --mass 60 --height 1.6 --rom-elbow -1 2
    run subject list
    grep -q "^S2 " out.txt || fail "subject list: $(cat out.txt)"
    grep -q "S3" out.txt && fail "a refused subject was stored"
    run subject show --code S2
    grep -q '"body_mass_kg": 95' out.txt || fail "subject show: $(cat out.txt)"
    run subject archive --code S2
    run subject list
    grep -q "^S2 " out.txt && fail "archived subject still listed"
    cat >wide.yaml <<'YAML'
exercise:
  name: too-wide
  duration: 10
  shoulder: {A: 0.3, B: 0.3, omega: 0.4, phi: 0}
  elbow: {A: 2.2, B: 0.5, omega: 0.5, phi: 0}
YAML
    expect_error "joint 2 (elbow)" exercise add --db $db --name wide --file wide.yaml
    sed 's/A: 2.2/A: 1.2/' wide.yaml >ok.yaml
    run exercise add --name reach --file ok.yaml --ramp-in 2
    expect_error "already exists" exercise add --db $db --name reach --file ok.yaml
    run exercise list
    grep -q "^paper " out.txt || fail "no paper preset: $(cat out.txt)"
    grep -q "^reach " out.txt || fail "no reach: $(cat out.txt)"
    grep -q "^wide " out.txt && fail "a refused exercise was stored"
    ;;
# verifies: RC-30
db_foreign_file_refused)
    printf 'not a database, just text %.0s' $(seq 1 40) >notes.txt
    cp notes.txt before.txt
    expect_error "is not an ExoRehab database" db init --db notes.txt
    cmp -s notes.txt before.txt || fail "the foreign file was changed"
    ;;
db_session_export)
    add_s2
    run session run --subject S2 --exercise paper --duration 3
    "$cli" simulate --subject s2 --duration 1 --csv sim.csv >/dev/null 2>&1 || fail "simulate failed"
    run session export --id 1 --csv session.csv --json session.json
    # Line 1: the units as a comment; line 2: the columns of `simulate --csv`.
    head -1 session.csv | grep -q '^# t \[s\],q_1 \[rad\],' || fail "units: $(head -1 session.csv)"
    [ "$(sed -n 2p session.csv)" = "$(head -1 sim.csv)" ] || fail "columns differ: $(sed -n 2p session.csv)"
    grep -q '"status": "completed"' session.json || fail "json: $(head -c 400 session.json)"
    grep -q '"events": \[' session.json || fail "json has no events"
    run session show --id 1 --json
    samples=$(json_number samples out.txt)
    [ "$(($(wc -l <session.csv) - 2))" -eq "$samples" ] || fail "CSV rows != $samples samples"
    expect_error "no session with id 9" session export --db $db --id 9 --csv none.csv
    [ -e none.csv ] && fail "an unknown session left a CSV"
    expect_error "give --csv FILE" session export --db $db --id 1
    run session list --json
    for key in id subject exercise status started_at ended_at end_reason; do
        grep -q "\"$key\"" out.txt || fail "session list --json lacks $key"
    done
    grep -q '"status": "completed"' out.txt || fail "not completed: $(cat out.txt)"
    expect_error "no exercise named 'nope'" session run --db $db --subject S2 --exercise nope
    expect_error "no subject with code 'S9'" session run --db $db --subject S9
    ;;
db_compact)
    # A file recorded by this build has nothing to rewrite; its log reads the same after.
    # (Layouts 1 and 2 rewritten, killed and resumed: tests/db/test_telemetry_compaction.cpp.)
    add_s2
    run session run --subject S2 --exercise paper --duration 3
    run session export --id 1 --csv before.csv
    run db compact --batch 7
    grep -q "0 chunks of older layouts to rewrite in layout 3" out.txt || fail "compact: $(cat out.txt)"
    grep -q "^0 chunks (0 samples) rewritten" out.txt || fail "compact: $(cat out.txt)"
    run session export --id 1 --csv after.csv
    cmp -s before.csv after.csv || fail "the export changed"
    expect_error "--batch" db compact --db $db --batch 0
    ;;
db_backup)
    # A consistent, checked copy; it exports what the original exports; never overwrites.
    add_s2
    run session run --subject S2 --exercise paper --duration 3
    run db backup --to copy.sqlite
    grep -q "backed up to copy.sqlite: .*, 1 sessions, [0-9]* log samples" out.txt ||
        fail "backup: $(cat out.txt)"
    grep -q "^integrity check: ok" out.txt || fail "backup: $(cat out.txt)"
    grep -q "^audit chain: ok ([0-9]* rows)" out.txt || fail "backup: $(cat out.txt)"
    [ "$(stat -c %a copy.sqlite)" = 600 ] || fail "the copy's mode is $(stat -c %a copy.sqlite)"
    [ -e copy.sqlite-wal ] && fail "the copy is not one file: $(ls)"
    run session export --id 1 --csv original.csv
    "$cli" session export --id 1 --csv restored.csv --db copy.sqlite >out.txt 2>err.txt ||
        fail "export from the copy: $(cat err.txt)"
    cmp -s original.csv restored.csv || fail "the copy exports another session"
    expect_error "never overwrites" db backup --db $db --to copy.sqlite
    expect_error "--to" db backup --db $db
    # An audit row edited in the database: the copy says so, and the command fails.
    sqlite3 $db "DROP TRIGGER audit_append_only_update;
        UPDATE audit SET user_name = 'bob' WHERE id = 1" || fail "could not edit"
    expect_error "did not pass its checks" db backup --db $db --to edited.sqlite
    grep -q "audit chain: row 1: its content does not match its hash" err.txt ||
        fail "the edited row was not named: $(cat err.txt)"
    ;;
# verifies: RC-41
db_report)
    add_s2
    run session run --subject S2 --exercise paper --duration 12
    run session run --subject S2 --exercise paper --duration 12 --reuse-weights
    # No display needed: the command picks Qt's offscreen platform itself.
    unset QT_QPA_PLATFORM DISPLAY WAYLAND_DISPLAY
    run report --session 2 --pdf session.pdf
    grep -q "report of 5 pages" out.txt || fail "report: $(cat out.txt)"
    [ "$(head -c 5 session.pdf)" = "%PDF-" ] || fail "session.pdf is not a PDF"
    run report --subject S2 --pdf progress.pdf
    grep -q "over 2 sessions" out.txt || fail "progress: $(cat out.txt)"
    if command -v pdftotext >/dev/null; then
        # Into files first: grep -q ending the pipe early would fail it under pipefail.
        pdftotext session.pdf session.txt && pdftotext progress.pdf progress.txt
        grep -q "learned in session 1" session.txt || fail "no warm start in the report"
        grep -q "Progress of subject S2" progress.txt || fail "no progress title"
        # The report prints the audit chain's head of its time: a witness the chain must hold.
        grep -q "audit head: row [0-9]*, sha256 [0-9a-f]\{64\}" session.txt ||
            fail "no audit head in the report"
        run audit verify --against session.txt
        grep -q "1 heads witnessed in session.txt: each is in the chain" out.txt ||
            fail "verify --against: $(cat out.txt)"
        hash=$(grep -o "sha256 [0-9a-f]\{64\}" session.txt | head -1 | cut -d' ' -f2)
        if [ "${hash:0:1}" = 0 ]; then forged="1${hash:1}"; else forged="0${hash:1}"; fi
        sed "s/$hash/$forged/" session.txt >forged.txt
        expect_error "disagrees with 1 of the 1 heads witnessed in forged.txt" \
            audit verify --db $db --against forged.txt
    fi
    expect_error "cannot read the witness file 'none.txt'" audit verify --db $db --against none.txt
    expect_error "no session with id 5" report --db $db --session 5 --pdf none.pdf
    expect_error "no subject with code 'S7'" report --db $db --subject S7 --pdf none.pdf
    expect_error "give either --session N" report --db $db --pdf none.pdf
    expect_error "cannot write the PDF file 'nowhere/r.pdf'" report --db $db --session 1 --pdf nowhere/r.pdf
    [ -e none.pdf ] || [ -e nowhere ] && fail "a failed report left a file"
    ls | grep -q '\.pdf\.' && fail "a temporary file was left: $(ls)"
    ;;
db_weight_reuse)
    add_s2
    # Seed 000's step start: the transient the paper measures, and that reuse shrinks.
    run session run --subject S2 --exercise paper --approach off
    run session run --subject S2 --exercise paper --reuse-weights --approach off
    grep -q "started from learned weights version 1" out.txt || fail "no reuse: $(cat out.txt)"
    run session show --id 1 --json
    first=$(json_number peak_s_norm out.txt)
    run session show --id 2 --json
    second=$(json_number peak_s_norm out.txt)
    awk -v a="$first" -v b="$second" 'BEGIN { exit !(b <= 0.3 * a) }' ||
        fail "peak ||s|| with reused weights $second > 0.3 x $first"
    echo "peak ||s||: first $first, with reused weights $second"
    ;;
# verifies: RC-29
db_weights_unfinished)
    add_s2
    run session run --subject S2 --exercise paper --duration 3
    grep -q "learned weights saved as version 1$" out.txt || fail "first: $(cat out.txt)"
    # An emergency stop: its weights are kept, but not offered by default.
    expect_error "session 2 aborted" session run --db $db --subject S2 --exercise paper \
        --duration 3 --inject estop@1
    grep -q "saved as version 2 (kept, but not offered by default" out.txt ||
        fail "aborted: $(cat out.txt)"
    run session run --subject S2 --exercise paper --duration 3 --reuse-weights
    grep -q "version 2 (id 2), learned in session 2 (aborted) not offered" out.txt ||
        fail "the aborted set not named: $(cat out.txt)"
    grep -q "started from learned weights version 1 (id 1), learned in session 1 (completed)$" \
        out.txt || fail "not the completed set: $(cat out.txt)"
    run session show --id 3 --json
    grep -q '"initial_weights_id": 1,' out.txt || fail "session 3: $(grep initial out.txt)"
    # Chosen on purpose: the aborted session's set, said to be one.
    run session run --subject S2 --exercise paper --duration 3 --weights-from-session 2
    grep -q "started from learned weights version 2 (id 2), learned in session 2 (aborted): chosen on purpose" \
        out.txt || fail "on purpose: $(cat out.txt)"
    run session show --id 4 --json
    grep -q '"initial_weights_id": 2,' out.txt || fail "session 4: $(grep initial out.txt)"
    expect_error "no session with id 9" session run --db $db --subject S2 --weights-from-session 9
    expect_error "excludes" session run --db $db --subject S2 --reuse-weights --weights-from-session 1
    expect_error "no session with id 5" session show --db $db --id 5
    ;;
# verifies: RC-31
db_crash_sigkill)
    add_s2
    write_lenient_config  # this test is about the kill
    "$cli" session run --db $db --subject S2 --exercise paper --realtime --config lenient.yaml \
        >run.txt 2>&1 &
    pid=$!
    sleep 10
    kill -9 $pid
    killed_at=$(date +%s.%N)
    wait $pid 2>/dev/null
    run db init
    grep -q "integrity check: ok" out.txt || fail "integrity: $(cat out.txt)"
    grep -q "now interrupted" err.txt || fail "no interrupted note: $(cat err.txt)"
    run session show --id 1 --json
    grep -q '"status": "interrupted"' out.txt || fail "status: $(grep status out.txt)"
    started=$(grep -o '"started_at": "[^"]*"' out.txt | sed 's/.*: "//; s/"$//')
    t_last=$(json_number t_last out.txt)
    samples=$(json_number samples out.txt)
    at_kill=$(awk -v k="$killed_at" -v s="$(date -d "$started" +%s.%N)" 'BEGIN { print k - s }')
    # The log covers the approach (t < 0) and the exercise: one sample a millisecond.
    awk -v n="$samples" -v k="$at_kill" 'BEGIN { exit !(n * 0.001 >= k - 1.5) }' ||
        fail "log holds $samples samples (up to t = $t_last s), the kill was at $at_kill s"
    first=$(json_number first_cycle out.txt)
    last=$(json_number last_cycle out.txt)
    [ "$samples" -eq $((last - first + 1)) ] ||
        fail "$samples samples for cycles $first..$last: some are missing"
    echo "killed at $at_kill s into the session; log holds $samples samples up to $t_last s"
    ;;
# verifies: RC-32
db_removed_mid_session)
    # Tried as a new user would: the file (and its -wal, -shm) deleted during the session.
    add_s2
    write_lenient_config
    "$cli" session run --db $db --subject S2 --exercise paper --realtime --duration 20 \
        --config lenient.yaml >run.txt 2>run.err &
    pid=$!
    sleep 3
    rm -f $db $db-wal $db-shm
    wait $pid && fail "session run exited 0 after its database file was removed: $(cat run.txt)"
    grep -qF "the database file was removed or replaced" run.err ||
        fail "no reason on stderr: $(cat run.err)"
    grep -qF "kept in the rescue file" run.txt || fail "no rescue said: $(cat run.txt)"
    grep -qF "chunks recorded" run.txt && fail "claims a record: $(cat run.txt)"
    grep -qF "weights saved" run.txt && fail "claims saved weights: $(cat run.txt)"
    rescue=$(ls $db.rescue-*.sqlite) || fail "no rescue file beside the database: $(ls)"
    [ "$(stat -c %a "$rescue")" = 600 ] || fail "rescue file mode $(stat -c %a "$rescue")"
    run db import-rescue "$rescue"
    grep -q "imported into .* as session 1: ended_early" out.txt || fail "import: $(cat out.txt)"
    grep -q "subject S2 created" out.txt || fail "subject not created: $(cat out.txt)"
    grep -q "learned weights stored as version 1" out.txt || fail "weights: $(cat out.txt)"
    run session show --id 1 --json
    samples=$(json_number samples out.txt)
    [ "${samples:-0}" -gt 1000 ] || fail "imported session has ${samples:-no} samples"
    grep -qF "removed or replaced" out.txt || fail "reason lost: $(head -c 800 out.txt)"
    echo "rescued and imported: $samples samples"
    ;;
# verifies: RC-32
db_import_rescue_bad_input)
    echo "not a database" >notes.txt
    expect_error "is not a rescue file" db import-rescue notes.txt --db $db
    [ -e $db ] && fail "a refused import created the database"
    expect_error "no rescue file 'missing.sqlite'" db import-rescue missing.sqlite --db $db
    run db init
    expect_error "it is an ExoRehab database" db import-rescue $db --db other.sqlite
    expect_error "without a RESCUE file imports the rescues this station kept for a clinic server" \
        db import-rescue --db $db
    ;;
*)
    fail "unknown case $case_name"
    ;;
esac
echo "ok: $case_name"
