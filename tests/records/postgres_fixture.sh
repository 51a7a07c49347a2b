#!/usr/bin/env bash
# CTest fixture: a throw-away PostgreSQL server for the records tests.
#   postgres_fixture.sh start DIR   initdb into DIR/data, start on 127.0.0.1 with a free port and
#                                   the unix socket in DIR; writes DIR/connection.env
#   postgres_fixture.sh stop DIR    stops it and removes DIR
# PostgreSQL refuses to run as root: as root the server runs as the unprivileged user
# "postgres" (Debian's package creates it), which owns DIR. When the server cannot be started,
# DIR/unavailable.txt says why; the script fails only in CI (CI set), so that the tests can
# skip outside CI and fail in CI.
set -uo pipefail
action=${1:?start|stop}
dir=${2:?directory}
bin=${PEDIS_PG_BIN:-/usr/lib/postgresql/15/bin}

as_owner() {
  if [ "$(id -u)" = 0 ]; then runuser -u postgres -- "$@"; else "$@"; fi
}

unavailable() {
  mkdir -p "$dir"
  echo "$1" > "$dir/unavailable.txt"
  echo "postgres_fixture: $1" >&2
  if [ -n "${CI:-}" ]; then exit 1; fi
  exit 0
}

stop() {
  if [ -f "$dir/data/postmaster.pid" ]; then
    as_owner "$bin/pg_ctl" -D "$dir/data" -m fast -w stop >/dev/null 2>&1 || true
  fi
  rm -rf "$dir"
}

case "$action" in
stop)
  stop
  exit 0 ;;
start)
  stop
  mkdir -p "$dir"
  [ -x "$bin/initdb" ] || unavailable "PostgreSQL is not installed ($bin/initdb missing); install the Debian package postgresql"
  if [ "$(id -u)" = 0 ]; then
    id postgres >/dev/null 2>&1 || unavailable "running as root and there is no user 'postgres' to run the server as"
    chown postgres: "$dir"
  fi
  # The server's user must reach DIR (build trees are usually world-traversable).
  as_owner test -w "$dir" || unavailable "the user running PostgreSQL cannot write $dir; move the build tree to a folder it can reach"
  password=$(head -c 18 /dev/urandom | base64 | tr -d '/+=')
  echo "$password" > "$dir/pwfile"
  [ "$(id -u)" = 0 ] && chown postgres: "$dir/pwfile"
  chmod 600 "$dir/pwfile"
  as_owner "$bin/initdb" -D "$dir/data" -U pedis --pwfile="$dir/pwfile" --auth-host=scram-sha-256 \
    --auth-local=trust -E UTF8 --locale=C.UTF-8 >"$dir/initdb.log" 2>&1 \
    || unavailable "initdb failed: $(tail -n 3 "$dir/initdb.log" | tr '\n' ' ')"
  rm -f "$dir/pwfile"
  port=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])') \
    || unavailable "no free port found on 127.0.0.1"
  # fsync off: the tests kill clients, never the server, and the disk is shared.
  as_owner "$bin/pg_ctl" -D "$dir/data" -l "$dir/server.log" -w -t 60 \
    -o "-c listen_addresses=127.0.0.1 -p $port -k $dir -c fsync=off -c max_connections=40" start >/dev/null 2>&1 \
    || unavailable "pg_ctl start failed: $(tail -n 3 "$dir/server.log" 2>/dev/null | tr '\n' ' ')"
  {
    echo "host=127.0.0.1"
    echo "port=$port"
    echo "user=pedis"
    echo "password=$password"
  } > "$dir/connection.env"
  chmod 600 "$dir/connection.env"
  echo "postgres_fixture: PostgreSQL running on 127.0.0.1:$port (socket in $dir)"
  exit 0 ;;
*)
  echo "usage: $0 start|stop DIR" >&2
  exit 2 ;;
esac
