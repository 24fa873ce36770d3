#!/usr/bin/env bash
# Scale-out, shown: a private sshd (Debian's openssh-server) on a spare loopback port, with its
# own host key, configuration and authorized key in a temporary directory, serves two ssh logins
# (root@127.0.0.1 and root@127.0.0.2, one job each); examples/pipelines/sweep.sh runs the same
# sweep once locally and once with --sshloginfile over those logins, and the two CSVs must have
# the same rows after sorting, the timing column (rtf) aside. Nothing is left running: the sshd
# is stopped on exit, whatever happens.
#
#   sweep_ssh.sh BUILD_DIR OUT_DIR [SWEEP OPTIONS...]
#     default sweep options: --hold --seeds 4 --duration 1 (a quick sweep of the machinery);
#     e.g. --seeds 2 --duration 2 runs the full perceptive loop instead.
# Exit 0 when the rows agree, 1 when not, 77 (CTest's skip) when no sshd can be started here,
# with the reason.
set -euo pipefail
build=$(cd "$1" && pwd)
out=$2
shift 2
sweep_args=("$@")
[ ${#sweep_args[@]} -gt 0 ] || sweep_args=(--hold --seeds 4 --duration 1)
here=$(cd "$(dirname "$0")/../.." && pwd)

skip() {
  echo "sweep_ssh: SKIPPED: $*" >&2
  exit 77
}
sshd=$(command -v sshd || echo /usr/sbin/sshd)
[ -x "$sshd" ] || skip "no sshd (install openssh-server: install-deps.sh)"
command -v ssh > /dev/null || skip "no ssh client"
command -v ssh-keygen > /dev/null || skip "no ssh-keygen"
command -v parallel > /dev/null || skip "no GNU parallel"

rm -rf "$out"
mkdir -p "$out"
out=$(cd "$out" && pwd)
tmp=$(mktemp -d)
sshd_pid=""
made_privsep=""
cleanup() {
  if [ -n "$sshd_pid" ]; then
    kill "$sshd_pid" 2> /dev/null || true
    wait "$sshd_pid" 2> /dev/null || true
  fi
  [ -n "$made_privsep" ] && rmdir /run/sshd 2> /dev/null
  rm -rf "$tmp"
}
trap cleanup EXIT

# sshd run as root needs its privilege separation directory (the Debian service creates it at
# start); an unprivileged sshd does not, and then only serves its own user.
if [ "$(id -u)" -eq 0 ] && [ ! -d /run/sshd ]; then
  mkdir -m 0755 /run/sshd 2> /dev/null || skip "cannot create /run/sshd"
  made_privsep=1
fi
user=$(id -un)
ssh-keygen -q -t ed25519 -N '' -C sweep-ssh-host -f "$tmp/host_key"
ssh-keygen -q -t ed25519 -N '' -C sweep-ssh-client -f "$tmp/client_key"
cp "$tmp/client_key.pub" "$tmp/authorized_keys"

# A spare port: try a few in the dynamic range until sshd binds one. (Asking the kernel for a
# free port and handing it over would race the same way.)
port=""
for try in 1 2 3 4 5 6 7 8; do
  p=$((20000 + (RANDOM % 20000)))
  # StrictModes no: the temporary directory lives under /tmp, which is world-writable, and
  # sshd's strict modes refuse key files below such a directory.
  cat > "$tmp/sshd_config" << EOF
Port $p
ListenAddress 127.0.0.1
ListenAddress 127.0.0.2
HostKey $tmp/host_key
AuthorizedKeysFile $tmp/authorized_keys
PidFile $tmp/sshd.pid
AllowUsers $user
StrictModes no
UsePAM no
PasswordAuthentication no
KbdInteractiveAuthentication no
PermitRootLogin prohibit-password
X11Forwarding no
AllowTcpForwarding no
PrintMotd no
EOF
  "$sshd" -t -f "$tmp/sshd_config" 2> "$tmp/sshd-test.log" ||
    skip "sshd refuses its configuration: $(head -1 "$tmp/sshd-test.log")"
  : > "$tmp/sshd.log"
  "$sshd" -D -e -f "$tmp/sshd_config" 2>> "$tmp/sshd.log" &
  sshd_pid=$!
  for _ in $(seq 50); do
    grep -q "Server listening on 127.0.0.2" "$tmp/sshd.log" && break
    kill -0 "$sshd_pid" 2> /dev/null || break
    sleep 0.1
  done
  if kill -0 "$sshd_pid" 2> /dev/null && grep -q "Server listening on 127.0.0.2" "$tmp/sshd.log"; then
    port=$p
    break
  fi
  kill "$sshd_pid" 2> /dev/null || true
  wait "$sshd_pid" 2> /dev/null || true
  sshd_pid=""
done
[ -n "$port" ] || skip "sshd did not start: $(tail -1 "$tmp/sshd.log")"

key=$(cut -d' ' -f1,2 "$tmp/host_key.pub")
printf '[127.0.0.1]:%s %s\n[127.0.0.2]:%s %s\n' "$port" "$key" "$port" "$key" > "$tmp/known_hosts"
ssh_cmd="ssh -F /dev/null -p $port -i $tmp/client_key -o IdentitiesOnly=yes -o BatchMode=yes"
ssh_cmd+=" -o UserKnownHostsFile=$tmp/known_hosts -o StrictHostKeyChecking=yes"
for host in 127.0.0.1 127.0.0.2; do
  $ssh_cmd "$user@$host" true 2> "$tmp/ssh.log" ||
    skip "ssh to the private sshd fails: $(tail -1 "$tmp/ssh.log")"
done
# One job per login (the 1/ prefix): two hosts as far as parallel is concerned.
printf '1/%s %s@127.0.0.1\n1/%s %s@127.0.0.2\n' "$ssh_cmd" "$user" "$ssh_cmd" "$user" \
  > "$out/sshlogins"

sweep=$here/examples/pipelines/sweep.sh
echo "sweep_ssh: sshd on 127.0.0.1/127.0.0.2 port $port; sweep ${sweep_args[*]}" >&2
"$sweep" --build "$build" "${sweep_args[@]}" --jobs 2 --out "$out/local"
"$sweep" --build "$build" "${sweep_args[@]}" --sshloginfile "$out/sshlogins" --out "$out/ssh"

# The jobs really went through sshd: one accepted login per job plus parallel's own probes.
accepted=$(grep -c "Accepted publickey for $user" "$tmp/sshd.log" || true)
cp "$tmp/sshd.log" "$out/sshd.log"
echo "sweep_ssh: $accepted ssh logins accepted" >&2

# Same rows, sorted, without rtf (a timing column: the last one).
rows() { tail -n +2 "$1" | awk -F, -v OFS=, '{ NF--; print }' | sort; }
local_rows=$(rows "$out/local/sweep.csv")
ssh_rows=$(rows "$out/ssh/sweep.csv")
n=$(printf '%s\n' "$local_rows" | grep -c . || true)
[ "$(head -1 "$out/local/sweep.csv")" = "$(head -1 "$out/ssh/sweep.csv")" ] || {
  echo "sweep_ssh: the CSV headers differ" >&2
  exit 1
}
if [ "$local_rows" != "$ssh_rows" ]; then
  echo "sweep_ssh: the rows differ (local < > ssh):" >&2
  diff <(printf '%s\n' "$local_rows") <(printf '%s\n' "$ssh_rows") >&2 || true
  exit 1
fi
# A sweep whose runs all failed to report would agree too: each row needs a report.
if printf '%s\n' "$local_rows" | awk -F, '$5 == "" { bad = 1 } END { exit !bad }'; then
  echo "sweep_ssh: a run has no report:" >&2
  printf '%s\n' "$local_rows" >&2
  exit 1
fi
[ "$n" -gt 0 ] && [ "$accepted" -ge "$n" ] || {
  echo "sweep_ssh: $n runs but only $accepted ssh logins" >&2
  exit 1
}
echo "sweep_ssh: $n rows, the same locally and over ssh:"
printf '%s\n' "$ssh_rows"
