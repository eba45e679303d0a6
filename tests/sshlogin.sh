#!/bin/sh
# make test-sshlogin: a study's job list spread by GNU parallel's --sshlogin,
# to this machine through ssh (an sshd of Debian's openssh-server started here
# on 127.0.0.1:2222 with keys of its own in BUILD/ssh/, stopped at the end):
# the quick cylinder study's runs, then --collect, whose tables must equal,
# byte for byte, those of the study running its own runs.  As root, from the
# top folder:  sh tests/sshlogin.sh BUILD
set -u
name=test-sshlogin sub=ssh
. tests/job_list_check.sh  # b, top, w=$top/$b/$sub
command -v parallel >/dev/null 2>&1 || fail "no GNU parallel (Debian: parallel)"
[ -x /usr/sbin/sshd ] || fail "no sshd (Debian: openssh-server)"
rm -rf "$w" && mkdir -p "$w" && chmod 700 "$w" || fail "cannot make $w"
ssh-keygen -q -t ed25519 -N '' -f "$w/host_key" || fail "ssh-keygen (host)"
ssh-keygen -q -t ed25519 -N '' -f "$w/client_key" || fail "ssh-keygen (client)"
cp "$w/client_key.pub" "$w/authorized_keys" && chmod 600 "$w/authorized_keys"
cat > "$w/sshd_config" <<CONF
ListenAddress 127.0.0.1
Port 2222
HostKey $w/host_key
AuthorizedKeysFile $w/authorized_keys
PermitRootLogin prohibit-password
PasswordAuthentication no
KbdInteractiveAuthentication no
UsePAM no
StrictModes no
PidFile $w/sshd.pid
CONF
mkdir -p /run/sshd
/usr/sbin/sshd -f "$w/sshd_config" -E "$w/sshd.log" || fail "sshd did not start ($w/sshd.log)"
trap '[ -f "$w/sshd.pid" ] && kill "$(cat "$w/sshd.pid")" 2>/dev/null' EXIT
ssh="ssh -p 2222 -i $w/client_key -o StrictHostKeyChecking=no -o UserKnownHostsFile=/dev/null -o LogLevel=ERROR -o BatchMode=yes"
$ssh root@127.0.0.1 true || fail "ssh to 127.0.0.1:2222 refused ($w/sshd.log)"

emit_jobs test-ssh
parallel --ssh "$ssh" --sshlogin 2/root@127.0.0.1 --workdir "$top" < "$list" >/dev/null 2>"$w/parallel.err" \
    || fail "parallel --sshlogin: $(head -3 "$w/parallel.err")"
collect_and_compare test-ssh ssh
echo "test-sshlogin: passed: $n runs by GNU parallel $(parallel --version | head -1 | cut -d' ' -f3) over ssh (--sshlogin 2/root@127.0.0.1), collected; the tables equal the study's own runs"
