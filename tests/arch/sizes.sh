#!/usr/bin/env bash
# The size rules of docs/architecture.md ("readable in one sitting"), checked on a source tree:
#   every .cpp/.h file in core/, studio/, render/ and patterns/ has at most MAX_FILE lines (default 600);
#   every function body there (a brace block opened at namespace, class or file scope after a
#   closing parenthesis, lambdas at that scope included) has at most MAX_FUNCTION lines (150).
# The scan is lexical: comments, string and character literals are blanked before braces are
# counted, which is enough for this code base (no braces in macros, no raw strings with braces).
# Usage: sizes.sh ROOT [MAX_FILE MAX_FUNCTION]
#   exit 0: clean; 1: each violation printed as file:line: what (lines): rule.
set -uo pipefail
root="${1:?usage: sizes.sh ROOT [MAX_FILE MAX_FUNCTION]}"
max_file="${2:-600}"
max_function="${3:-150}"
cd "$root" || exit 2
status=0
files=$(find core studio render patterns -type f \( -name '*.cpp' -o -name '*.h' \) 2>/dev/null | sort)
[ -n "$files" ] || { echo "sizes.sh: no sources under $root/{core,studio,render,patterns}"; exit 2; }
for f in $files; do
  awk -v file="$f" -v max_file="$max_file" -v max_fn="$max_function" '
    # Blanks comments and literals of one line; `in_comment` carries a /* ... */ across lines.
    function clean(s,    out, i, c, n, q) {
      out = ""; n = length(s); i = 1
      while (i <= n) {
        c = substr(s, i, 1)
        if (in_comment) {
          if (substr(s, i, 2) == "*/") { in_comment = 0; i += 2 } else i++
          continue
        }
        if (substr(s, i, 2) == "//") break
        if (substr(s, i, 2) == "/*") { in_comment = 1; i += 2; continue }
        if (c == "\"" || c == "\x27") {
          q = c; i++
          while (i <= n && substr(s, i, 1) != q) { if (substr(s, i, 1) == "\\") i++; i++ }
          i++; out = out q q; continue
        }
        out = out c; i++
      }
      return out
    }
    BEGIN { depth = 0; header = ""; kind[0] = "top" }
    {
      line = clean($0)
      n = length(line)
      for (i = 1; i <= n; i++) {
        c = substr(line, i, 1)
        if (c == "{") {
          parent = kind[depth]
          k = "other"
          if (header ~ /(^|[^A-Za-z0-9_])namespace([^A-Za-z0-9_]|$)/) k = "ns"
          else if (header ~ /extern[ \t]*""/) k = "ns"
          else if (header ~ /(^|[^A-Za-z0-9_])(class|struct|union)[ \t]/ && header !~ /\(/) k = "class"
          else if ((parent == "top" || parent == "ns" || parent == "class") && header ~ /\)/ &&
                   header !~ /(^|[^A-Za-z0-9_])enum([^A-Za-z0-9_]|$)/) k = "func"
          depth++; kind[depth] = k; start[depth] = NR
          name[depth] = header
          header = ""
        } else if (c == "}") {
          if (depth > 0) {
            if (kind[depth] == "func" && NR - start[depth] + 1 > max_fn) {
              h = name[depth]; gsub(/^[ \t]+|[ \t]+$/, "", h); gsub(/[ \t]+/, " ", h)
              if (length(h) > 70) h = substr(h, length(h) - 69)
              printf "%s:%d: function (%d lines) %s: more than %d lines\n", file, start[depth],
                     NR - start[depth] + 1, h, max_fn
              bad = 1
            }
            depth--
          }
          header = ""
        } else if (c == ";") {
          header = ""
        } else {
          header = header c
        }
      }
      header = header " "
      if (line ~ /^[ \t]*#/) header = ""
    }
    END {
      if (NR > max_file) { printf "%s:1: file (%d lines): more than %d lines\n", file, NR, max_file; bad = 1 }
      exit bad ? 1 : 0
    }' "$f" || status=1
done
exit "$status"
