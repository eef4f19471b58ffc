#!/usr/bin/env bash
# accounts_cli_test.sh CASE CLI WORKDIR: the accounts, --user and the audit trail end to end.
# Passwords come from files on descriptors 3 and 4 (--password-fd, --new-password-fd); stdin
# is /dev/null, so a command that wanted a terminal would fail, never wait.
set -uo pipefail
case_name=$1
cli=$2
work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
db=clinic.sqlite
admin_pw='Admin-passphrase-4417'
anna_pw='Anna-passphrase-9023'
printf '%s\n' "$admin_pw" >admin.pw
printf '%s\n' "$anna_pw" >anna.pw
printf '%s\n' 'a-wrong-password' >wrong.pw

fail() { echo "FAIL: $*"; exit 1; }
# run ARGS...: exorehab-cli with the output kept (each run's in its own numbered files).
n=0
run() {
    n=$((n + 1))
    "$cli" "$@" </dev/null >"out.$n.txt" 2>"err.$n.txt" || fail "'$*' failed: $(cat err.$n.txt)"
    cp "out.$n.txt" out.txt
}
expect_error() {
    local needle=$1
    shift
    n=$((n + 1))
    if "$cli" "$@" </dev/null >"out.$n.txt" 2>"err.$n.txt"; then fail "'$*' exited 0"; fi
    grep -qF -- "$needle" "err.$n.txt" || fail "'$*' did not say '$needle': $(cat err.$n.txt)"
}
as_admin=(--user root --password-fd 3)
as_anna=(--user anna --password-fd 3)
setup_accounts() {
    run user add --db $db --name root --role admin --display-name "Head of unit" \
        --new-password-fd 4 4<admin.pw
    run user add --db $db --name anna --role therapist --display-name "Anna Berg" \
        "${as_admin[@]}" --new-password-fd 4 3<admin.pw 4<anna.pw
}
add_subject() {
    run subject add --db $db --code S2 --sex M --birth-year 1980 --mass 95 --height 1.88 \
        "${as_anna[@]}" 3<anna.pw
}
# verify_fails NEEDLE FILE: `audit verify` on FILE exits non-zero and names NEEDLE.
verify_fails() {
    expect_error "$1" audit verify --db "$2" "${as_admin[@]}" 3<admin.pw
}

case $case_name in
# verifies: RC-35 RC-36
accounts_users)
    expect_error "the first account must be an administrator" user add --db $db --name anna \
        --role therapist --new-password-fd 4 4<anna.pw
    expect_error "at least 10" user add --db $db --name root --role admin --new-password-fd 4 \
        4< <(printf 'short\n')
    expect_error "no terminal" user add --db $db --name root --role admin
    setup_accounts
    # Once an account exists, every data command needs --user and its password.
    expect_error "give --user NAME" subject list --db $db
    expect_error "wrong user name or password" subject list --db $db --user anna \
        --password-fd 3 3<wrong.pw
    expect_error "no terminal" subject list --db $db --user anna
    expect_error "wrong user name or password" subject list --db $db --user nobody \
        --password-fd 3 3<anna.pw
    add_subject
    run subject list --db $db "${as_anna[@]}" 3<anna.pw
    grep -q "^S2 " out.txt || fail "subject list: $(cat out.txt)"
    expect_error "user 'anna' (therapist) may not archive subjects: that needs the administrator role" \
        subject archive --db $db --code S2 "${as_anna[@]}" 3<anna.pw
    expect_error "may not manage accounts" user add --db $db --name bob --role therapist \
        "${as_anna[@]}" --new-password-fd 4 3<anna.pw 4<anna.pw
    run subject archive --db $db --code S2 "${as_admin[@]}" 3<admin.pw
    run user list --db $db "${as_admin[@]}" 3<admin.pw
    grep -q "^anna .*therapist .*active .*Anna Berg" out.txt || fail "user list: $(cat out.txt)"
    # Her own password: the old one on fd 3, the new one on fd 4.
    printf '%s\n' 'Anna-new-passphrase-1' >anna2.pw
    run user passwd --db $db --name anna "${as_anna[@]}" --new-password-fd 4 3<anna.pw 4<anna2.pw
    run subject list --db $db --user anna --password-fd 3 3<anna2.pw
    # Five failures lock her out; the right password is then refused too.
    for i in 1 2 3 4; do
        expect_error "attempt" subject list --db $db --user anna --password-fd 3 3<wrong.pw
    done
    expect_error "locked for 5 minutes" subject list --db $db --user anna --password-fd 3 3<wrong.pw
    expect_error "locked out" subject list --db $db --user anna --password-fd 3 3<anna2.pw
    run user list --db $db "${as_admin[@]}" 3<admin.pw
    grep -q "^anna .*locked" out.txt || fail "user list after lock-out: $(cat out.txt)"
    run user disable --db $db --name anna "${as_admin[@]}" 3<admin.pw
    run audit list --db $db --as root --password-fd 3 --user anna 3<admin.pw
    grep -q "login.lockout" out.txt || fail "audit list: no lock-out: $(cat out.txt)"
    # Scripts read the stored keys and values as they are (the GUI words them, not this).
    grep -q ' login.lockout  *account anna  *{"failed_attempts":5,"locked_until":"[^"]*Z","via":"cli"}$' \
        out.txt || fail "audit list: the lock-out's stored JSON changed: $(cat out.txt)"
    run audit list --db $db --as root --password-fd 3 --subject S2 --json 3<admin.pw
    grep -q '"action": "subject.archive"' out.txt || fail "audit list --subject: $(cat out.txt)"
    expect_error "is not a date" audit list --db $db --as root --password-fd 3 --since soon \
        3<admin.pw
    run audit verify --db $db "${as_admin[@]}" 3<admin.pw
    grep -q "the chain and its head hold" out.txt || fail "audit verify: $(cat out.txt)"
    ;;
# verifies: RC-34
accounts_audit_tamper)
    # A day of use: accounts, a subject, sessions (one e-stopped), exports, a report.
    setup_accounts
    add_subject
    run session run --db $db --subject S2 --exercise paper --duration 1 "${as_anna[@]}" 3<anna.pw
    expect_error "aborted" session run --db $db --subject S2 --exercise paper --duration 1 \
        --inject estop@0.5 --reuse-weights "${as_anna[@]}" 3<anna.pw
    run session export --db $db --id 1 --csv s.csv --json s.json "${as_anna[@]}" 3<anna.pw
    grep -q '"user_name": "anna"' s.json || fail "the session's JSON does not name anna"
    # An assessment is anna's too, as a session is (it was once the "before accounts" user's).
    run session assess --db $db --subject S2 "${as_anna[@]}" 3<anna.pw
    assess_id=$(sed -n 's/^session \([0-9]*\) (S2, passive stretch assessment.*/\1/p' out.txt)
    run session export --db $db --id "$assess_id" --json a.json "${as_anna[@]}" 3<anna.pw
    grep -q '"user_name": "anna"' a.json || fail "the assessment does not name anna"
    run report --db $db --session 1 --pdf s.pdf "${as_anna[@]}" 3<anna.pw
    run audit verify --db $db "${as_admin[@]}" 3<admin.pw
    run audit list --db $db --as root --password-fd 3 --subject S2 3<admin.pw
    for a in session.start session.estop session.abort session.end weights.saved \
        weights.reused export.csv export.json export.pdf; do
        grep -q " $a " out.txt || fail "audit list: no $a: $(cat out.txt)"
    done
    rows=$(sqlite3 $db 'SELECT max(id) FROM audit')
    [ "$rows" -gt 10 ] || fail "only $rows audit rows"
    # An edited row: refused by the trigger; edited after dropping it, it is named.
    cp $db edited.sqlite
    sqlite3 edited.sqlite "UPDATE audit SET user_name = 'bob' WHERE id = 5" 2>sqlite.err &&
        fail "the trigger let an audit row be edited"
    grep -q "append-only" sqlite.err || fail "sqlite3: $(cat sqlite.err)"
    sqlite3 edited.sqlite "DROP TRIGGER audit_append_only_update;
        UPDATE audit SET user_name = 'bob' WHERE id = 5" || fail "could not edit"
    verify_fails "row 5: its content does not match its hash" edited.sqlite
    # A row deleted after dropping the trigger: the row after it is named.
    cp $db deleted.sqlite
    sqlite3 deleted.sqlite "DROP TRIGGER audit_append_only_delete; DELETE FROM audit WHERE id = 7" ||
        fail "could not delete"
    verify_fails "row 8: its previous hash is not row 6's hash" deleted.sqlite
    # The last row removed: the head, outside the chain, still names it.
    cp $db truncated.sqlite
    sqlite3 truncated.sqlite "DROP TRIGGER audit_append_only_delete;
        DELETE FROM audit WHERE id = (SELECT max(id) FROM audit)" || fail "could not truncate"
    verify_fails "the chain ends at row $((rows - 1)) but its head names row $rows" truncated.sqlite
    # The original still holds.
    run audit verify --db $db "${as_admin[@]}" 3<admin.pw
    ;;
# verifies: RC-35
accounts_no_secrets)
    # Commands run with known passwords; neither a password nor its hash may appear in any
    # output: files written, stdout, stderr, the trail.
    setup_accounts
    add_subject
    run session run --db $db --subject S2 --exercise paper --duration 1 \
        "${as_anna[@]}" 3<anna.pw
    run session export --db $db --id 1 --csv s.csv --json s.json "${as_anna[@]}" 3<anna.pw
    run session show --db $db --id 1 --json "${as_anna[@]}" 3<anna.pw
    run user list --db $db --json "${as_admin[@]}" 3<admin.pw
    run audit list --db $db --as root --password-fd 3 --json 3<admin.pw
    expect_error "wrong user name or password" subject list --db $db --user anna \
        --password-fd 3 3<wrong.pw
    sqlite3 $db "SELECT password_hash FROM account WHERE password_hash IS NOT NULL" >hashes.secret
    [ "$(wc -l <hashes.secret)" -eq 2 ] || fail "expected 2 hashes: $(cat hashes.secret)"
    grep -q '^\$argon2id\$v=19\$m=' hashes.secret || fail "not Argon2id: $(cat hashes.secret)"
    sqlite3 $db "SELECT * FROM audit" >audit_rows.txt
    outputs=(out.*.txt err.*.txt s.csv s.json audit_rows.txt)
    for secret in "$admin_pw" "$anna_pw" 'a-wrong-password'; do
        grep -lF -- "$secret" "${outputs[@]}" && fail "a password appears in the outputs above"
    done
    while read -r hash; do
        grep -lF -- "$hash" "${outputs[@]}" && fail "a password hash appears in the outputs above"
        # The salt and digest part alone neither.
        grep -lF -- "${hash##*\$}" "${outputs[@]}" && fail "a digest appears in the outputs above"
    done <hashes.secret
    ;;
*)
    fail "unknown case $case_name"
    ;;
esac
echo "PASS: $case_name"
