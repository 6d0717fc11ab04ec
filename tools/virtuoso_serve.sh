#!/usr/bin/env bash
# Start Virtuoso Open Source 7 (Debian: apt-get install virtuoso-opensource) as a care home's
# shared robot memory, in its own folder, on loopback, and let SPARQL clients update it:
#   tools/virtuoso_serve.sh DIR [HTTP_PORT [SQL_PORT]]     (defaults 8890 and 1111)
# then point robots at it:  eli chat --memory sparql:http://127.0.0.1:HTTP_PORT/sparql --robot NAME
# Virtuoso's /sparql takes queries and updates at one URL, and its default graph is already the
# union of its graphs. The server runs in the foreground of a background job; its pid is in
# DIR/virtuoso.pid (stop it with: kill "$(cat DIR/virtuoso.pid)"). The dba password is Virtuoso's
# default: keep the ports on loopback, or change it (isql-vt ... "SET PASSWORD dba NEW;").
set -euo pipefail

dir=${1:?usage: tools/virtuoso_serve.sh DIR [HTTP_PORT [SQL_PORT]]}
http_port=${2:-8890}
sql_port=${3:-1111}
command -v virtuoso-t >/dev/null || { echo "virtuoso-t not found: apt-get install virtuoso-opensource" >&2; exit 1; }
mkdir -p "$dir"
dir=$(cd "$dir" && pwd)
cat > "$dir/virtuoso.ini" <<INI
[Database]
DatabaseFile = $dir/virtuoso.db
ErrorLogFile = $dir/virtuoso.log
LockFile = $dir/virtuoso.lck
TransactionFile = $dir/virtuoso.trx
xa_persistent_file = $dir/virtuoso.pxa
[TempDatabase]
DatabaseFile = $dir/virtuoso-temp.db
TransactionFile = $dir/virtuoso-temp.trx
[Parameters]
ServerPort = 127.0.0.1:$sql_port
DisableUnixSocket = 1
NumberOfBuffers = 10000
MaxDirtyBuffers = 6000
DirsAllowed = ., $dir
[HTTPServer]
ServerPort = 127.0.0.1:$http_port
ServerRoot = /var/lib/virtuoso-opensource-7/vsp
EnabledGzipContent = 0
INI
virtuoso-t +configfile "$dir/virtuoso.ini" +foreground >"$dir/virtuoso.out" 2>&1 &
echo $! > "$dir/virtuoso.pid"
for _ in $(seq 1 600); do
  if curl -sf -o /dev/null "http://127.0.0.1:$http_port/sparql?query=ASK%7B%7D"; then
    echo 'GRANT SPARQL_UPDATE TO "SPARQL";' | isql-vt "127.0.0.1:$sql_port" dba dba >/dev/null
    echo "virtuoso: sparql:http://127.0.0.1:$http_port/sparql (pid $(cat "$dir/virtuoso.pid"))"
    exit 0
  fi
  kill -0 "$(cat "$dir/virtuoso.pid")" 2>/dev/null || { echo "virtuoso exited; see $dir/virtuoso.log" >&2; exit 1; }
  sleep 0.1
done
echo "virtuoso did not answer on port $http_port within 60 s; see $dir/virtuoso.log" >&2
exit 1
