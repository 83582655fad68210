#!/usr/bin/env bash
# The Debian packages as a lab installs them (issue: operations): cpack makes them from the built
# tree, `dpkg -x` unpacks them into a clean folder (no root, no chroot), and the installed programs
# run from there: the CLI imports the installed sample, the server starts from the systemd unit's
# own ExecStart line with the installed config file (paths moved into the folder), serves the CLI,
# and stops with exit 0 on SIGTERM. Also checks each package's Depends and the server's scripts.
# Usage: package_test.sh BUILD_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
work=$(mktemp -d /tmp/ts-package-test.XXXXXX)
trap 'kill "${server_pid:-}" 2>/dev/null || true; rm -rf "$work"' EXIT
fail() { echo "package_test: $*" >&2; exit 1; }

(cd "$build" && cpack -G DEB -B "$work/packages" >"$work/cpack.log" 2>&1) || { cat "$work/cpack.log"; fail "cpack failed"; }
for name in tunnelsight-server tunnelsight-cli tunnelsight-viewer; do
  deb=$(ls "$work/packages/${name}_"*.deb 2>/dev/null | head -1)
  [ -n "$deb" ] || fail "no ${name} package in $work/packages: $(ls "$work/packages")"
  depends=$(dpkg-deb -f "$deb" Depends)
  echo "$name: Depends: $depends"
  case "$depends" in *libc6*) ;; *) fail "$name: Depends lacks libc6 (dpkg-shlibdeps did not run?): $depends" ;; esac
  dpkg -x "$deb" "$work/root"
done
server_deb=$(ls "$work/packages/tunnelsight-server_"*.deb)
for dep in adduser libsqlite3 libprotobuf; do
  dpkg-deb -f "$server_deb" Depends | grep -q "$dep" || fail "tunnelsight-server does not depend on $dep"
done
dpkg-deb -e "$server_deb" "$work/control"
for script in postinst prerm postrm conffiles; do [ -f "$work/control/$script" ] || fail "tunnelsight-server has no $script"; done
grep -qx /etc/tunnelsight/server.toml "$work/control/conffiles" || fail "server.toml is not a conffile"
viewer_deb=$(ls "$work/packages/tunnelsight-viewer_"*.deb)
dpkg-deb -f "$viewer_deb" Depends | grep -q libglfw3 || fail "tunnelsight-viewer does not depend on libglfw3"

root="$work/root"
for f in usr/bin/tunnelsight-server usr/bin/tunnelsight usr/bin/tunnelsight-viewer lib/systemd/system/tunnelsight-server.service \
         etc/tunnelsight/server.toml usr/share/tunnelsight/samples/memorial-615b/experiment.toml; do
  [ -e "$root/$f" ] || fail "the packages do not install /$f"
done
"$root/usr/bin/tunnelsight-server" --help | grep -q -- "--config FILE" || fail "installed server --help lacks --config"
"$root/usr/bin/tunnelsight" --help >/dev/null || fail "installed tunnelsight --help failed"
"$root/usr/bin/tunnelsight-viewer" --help >/dev/null || fail "installed tunnelsight-viewer --help failed"

# The installed config with the database and port moved into the test's folder.
db="$work/var/tunnelsight.db"
mkdir -p "$work/var" "$work/etc"
"$root/usr/bin/tunnelsight" --db "$db" import "$root/usr/share/tunnelsight/samples/memorial-615b" >"$work/import.log"
sed -e "s|^db = .*|db = \"$db\"|" -e 's|^listen = .*|listen = "127.0.0.1:0"|' \
  "$root/etc/tunnelsight/server.toml" >"$work/etc/server.toml"
grep -q "^db = \"$db\"" "$work/etc/server.toml" || fail "the installed server.toml has no db line"

# The unit's ExecStart, word for word, with /usr and /etc moved into the folder.
exec_start=$(sed -n 's/^ExecStart=//p' "$root/lib/systemd/system/tunnelsight-server.service")
[ -n "$exec_start" ] || fail "the unit has no ExecStart"
command_line=$(echo "$exec_start" | sed -e "s|/usr/bin/|$root/usr/bin/|" -e "s|/etc/tunnelsight/server.toml|$work/etc/server.toml|")
echo "unit: ExecStart=$exec_start"
# shellcheck disable=SC2086
$command_line >"$work/server.out" 2>"$work/server.err" &
server_pid=$!
for _ in $(seq 100); do grep -q '^listening on ' "$work/server.out" && break; sleep 0.1; done
address=$(sed -n 's/^listening on //p' "$work/server.out" | head -1)
[ -n "$address" ] || { cat "$work/server.err"; fail "the installed server did not say where it listens"; }
"$root/usr/bin/tunnelsight" --server "$address" list >"$work/list.out" || fail "tunnelsight list against the installed server failed"
grep -q memorial-615b "$work/list.out" || fail "the installed server does not list the sample: $(cat "$work/list.out")"
kill -TERM "$server_pid"
code=0; wait "$server_pid" || code=$?
server_pid=
[ "$code" = 0 ] || { cat "$work/server.err"; fail "the installed server exited $code on SIGTERM"; }
grep -q 'level=info msg="settings read from ' "$work/server.err" || { cat "$work/server.err"; fail "no config line in the log"; }
if command -v systemd-analyze >/dev/null; then
  # Only the executable's absence from this machine's /usr/bin may be reported.
  problems=$(systemd-analyze verify "$root/lib/systemd/system/tunnelsight-server.service" 2>&1 | grep -v 'is not executable' || true)
  [ -z "$problems" ] || fail "systemd-analyze verify: $problems"
fi
echo "package_test: ok ($(ls "$work/packages" | tr '\n' ' '))"
