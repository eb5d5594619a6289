#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# `ovaldem view` beyond loopback (issue 18): --host 0.0.0.0 makes a random
# token and prints it once, in the address to open; requests without it get
# 401, the page trades `?token=` for an HttpOnly SameSite=Strict cookie and
# scripts send `Authorization: token T`. A token given with --token is never
# printed; a malformed one is refused; on loopback nothing changes.
#   view_token.sh OVALDEM STATES_DIR WORKDIR
set -euo pipefail
ovaldem=$1 states=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
cd "$work"

pid=
stop() { if [ -n "$pid" ]; then kill -INT "$pid" 2>/dev/null || true; wait "$pid" || true; pid=; fi; }
trap stop EXIT
# Starts the viewer with the given options, its output in $1.log; sets pid and port.
start() {
  local log=$1; shift
  "$ovaldem" view "$states" --port 0 --out out "$@" > "$log.log" 2>&1 &
  pid=$!
  for _ in $(seq 100); do
    grep -q ' at http://' "$log.log" && break
    sleep 0.1
  done
  port=$(grep -o -E ' at http://[^ ]+:[0-9]+/' "$log.log" | grep -o -E '[0-9]+/$' | tr -d /)
  [ -n "$port" ] || { echo "$log: no address printed:"; cat "$log.log"; exit 1; }
}
code() { curl -s -o /dev/null -w '%{http_code}' "$@"; }
expect() {  # expect WHAT WANT GOT
  [ "$2" = "$3" ] || { echo "$1: expected $2, got $3"; exit 1; }
}

# Beyond loopback, a generated token.
start generated --host 0.0.0.0
token=$(grep -o -E '\?token=[0-9a-f]{64}  \(Ctrl-C' generated.log | cut -c8-71)
[ ${#token} = 64 ] || { echo "no 64-digit token in the address:"; cat generated.log; exit 1; }
base=http://127.0.0.1:$port
expect "no token" 401 "$(code "$base/api/status")"
expect "no token, the page" 401 "$(code "$base/")"
curl -s "$base/api/info" | python3 -c 'import json, sys; assert json.load(sys.stdin)["error"].startswith("this viewer needs its token")' || { echo "401 without a JSON error"; exit 1; }
expect "wrong token" 401 "$(code -H "Authorization: token ${token%?}x" "$base/api/status")"
expect "header" 200 "$(code -H "Authorization: token $token" "$base/api/status")"
curl -s -D headers.txt -o /dev/null "$base/?token=$token"
grep -q -i "^Set-Cookie: ovaldem_token_$port=$token; Path=/; HttpOnly; SameSite=Strict" headers.txt ||
  { echo "no cookie for ?token=:"; cat headers.txt; exit 1; }
expect "cookie" 200 "$(code -b "ovaldem_token_$port=$token" "$base/api/info")"
stop
expect "the token printed once (in the address)" 1 "$(grep -c "$token" generated.log)"
grep -q 'has the token in this address' generated.log || { echo "no note on who may drive the run"; exit 1; }

# A token given is required and never printed.
given=a-given.token_of_24chars
start given --host 0.0.0.0 --token "$given"
expect "given, no token" 401 "$(code "http://127.0.0.1:$port/api/status")"
expect "given, header" 200 "$(code -H "Authorization: token $given" "http://127.0.0.1:$port/api/status")"
stop
if grep -q -e "$given" -e '?token=' given.log; then echo "the given token was printed:"; cat given.log; exit 1; fi

# Malformed: one line, status 1, nothing served.
set +e
"$ovaldem" view "$states" --port 0 --host 0.0.0.0 --token short > short.log 2>&1
status=$?
set -e
expect "a short token's status" 1 "$status"
grep -q "^ovaldem: error: --token: give 16 to 256 letters" short.log || { echo "short token:"; cat short.log; exit 1; }

# Loopback as before: no token.
start loopback
expect "loopback" 200 "$(code "http://127.0.0.1:$port/api/status")"
stop
if grep -q token loopback.log; then echo "a token on loopback:"; cat loopback.log; exit 1; fi
echo "view token checks passed"
