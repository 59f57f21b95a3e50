#!/bin/sh
# A client of trajbench's ask/tell protocol (algorithms/EXTERNAL.md) in POSIX sh and awk:
# random search in batches of $1 (default 10), seeded from the hello. awk reads the hello's
# fields with plain string matching; the numbers it prints (%.17g) read back exactly.
# mawk (Debian's awk) reads a pipe in blocks unless told to read line by line.
interactive=
if awk -W version 2>/dev/null | grep -q mawk; then interactive="-W interactive"; fi
exec awk $interactive -v batch="${1:-10}" '
function field(text, name,    start, rest) {
  start = index(text, "\"" name "\":")
  rest = substr(text, start + length(name) + 3)
  return rest
}
function numbers(text, out,    inner, n) {   # the first [a,b,...] of text into out[1..n]
  inner = substr(text, index(text, "[") + 1)
  inner = substr(inner, 1, index(inner, "]") - 1)
  return split(inner, out, ",")
}
NR == 1 {
  dimension = field($0, "dimension") + 0
  numbers(field($0, "lower"), lower)
  numbers(field($0, "upper"), upper)
  remaining = field($0, "budget") + 0
  srand(field($0, "seed") % 2147483647)
}
NR == 1 || index($0, "\"values\"") {
  if (NR > 1) remaining = field($0, "remaining") + 0
  if (remaining == 0) exit 0
  count = remaining < batch ? remaining : batch
  line = "{\"type\":\"ask\",\"points\":["
  for (j = 0; j < count; ++j) {
    line = line (j ? "," : "") "["
    for (i = 1; i <= dimension; ++i) {
      x = lower[i] + rand() * (upper[i] - lower[i])
      line = line (i > 1 ? "," : "") sprintf("%.17g", x)
    }
    line = line "]"
  }
  print line "]}"
  fflush()
}
'
