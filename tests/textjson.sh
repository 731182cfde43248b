#!/bin/sh
# textjson.sh - text and JSON are two renderings of one result. Every golden
# script's eig, modes, compare, tf, trim and linearize commands run once as text and once
# with --json; each number the text shows (to its printed figures, sign aside: factors print
# -root) must be in the command's JSON, and each 'not available: MODEL' line must name a
# model the JSON has, so no row or note exists in text alone. A floor ('< 1e-9', '<= 1e-10':
# a value below what is shown) and a section of a document ('§9') are no data.
. "$(dirname "$0")/lib.sh"
cd "$top_srcdir"
if ! command -v python3 >/dev/null 2>&1; then
    echo "ok 1 # SKIP python3 not installed"
    echo "1..1"
    exit 0
fi
for spl in tests/golden/*.spl; do
    name=$(basename "$spl" .spl)
    grep -qE '^(eig|modes|compare|tf|trim|linearize)( |$)' "$spl" || continue
    mkdir -p "$TMPD/w-$name"
    # each line after a marker; nothing that writes files or plots (they change no analysis)
    awk '!/^[[:space:]]*(#|$)/ && !/^(plot|sim|record|save|export|tui|quit|source)( |$)/ {
        n++; print "echo @@" n " " $0; print }' "$spl" >"$TMPD/s-$name"
    "$SPLANE" -k -o "$TMPD/w-$name" -f "$TMPD/s-$name" >"$TMPD/t-$name" 2>/dev/null </dev/null || true
    "$SPLANE" --json -k -o "$TMPD/w-$name" -f "$TMPD/s-$name" >"$TMPD/j-$name" 2>/dev/null </dev/null || true
    if python3 - "$TMPD/t-$name" "$TMPD/j-$name" >"$TMPD/why" 2>&1 <<'PY'
import json, re, sys
text = open(sys.argv[1], encoding="utf-8").read().splitlines()
jsl = open(sys.argv[2], encoding="utf-8").read().splitlines()
NUM = re.compile(r"(?<![A-Za-z_0-9.'^])[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?(?![A-Za-z_0-9])")

bad, checked = [], 0

def tol(s):
    s = s.lstrip("+-")
    m = re.match(r"(\d*)(?:\.(\d*))?(?:[eE]([-+]?\d+))?$", s)
    dec = len(m.group(2) or "")
    exp = int(m.group(3) or 0)
    return 0.5 * 10 ** (exp - dec)

# the blocks of output after each marker, by marker number
cur = None
tcmd, tblk = {}, {}
for l in text:
    m = re.match(r"^@@(\d+) (.*)$", l)
    if m:
        cur = m.group(1)
        tcmd[cur] = m.group(2)
        tblk[cur] = []
    elif cur:
        tblk[cur].append(l)
jblk, cur = {}, None
for l in jsl:
    if l.startswith('{"cmd":"echo","text":"@@'):
        cur = json.loads(l)["text"][2:].split(" ", 1)[0]
        jblk[cur] = []
    elif cur:
        jblk[cur].append(l)
for k, cmd in tcmd.items():
    if not re.match(r"(eig|modes|compare|tf|trim|linearize)( |$)", cmd) or ";" in cmd:
        continue
    js = "\n".join(jblk.get(k, []))
    if '"error"' in js:
        continue
    jnums = []
    for m in NUM.finditer(js):
        try:
            jnums.append(abs(float(m.group(0))))
        except ValueError:
            pass
    cont, prev = False, ""
    for l in tblk[k]:
        if not l.startswith("  "):  # a title
            cont, prev = False, l.rstrip()
            continue
        if l.startswith("  err %") or l.startswith("  (left out"):
            cont = True  # a legend and its continuation lines
            continue
        if cont and l.startswith("    "):
            continue
        cont = False
        na = re.search(r"not available: (\S+)", l)
        if na and '"model":"%s"' % na.group(1) not in js:
            bad.append("%s: text says 'not available: %s', JSON does not" % (cmd, na.group(1)))
        body = re.sub(r"\^\d+|\b1/s'?", "", l)  # powers and units are no data
        body = re.sub(r"<=? [-+]?[\d.]+(e[-+]?\d+)?|§\d+", "", body)  # floors, sections
        if re.search(r"<=?$", prev):  # a floor wrapped to this line
            body = re.sub(r"^\s*[-+]?[\d.]+(e[-+]?\d+)?", "", body)
        prev = l.rstrip()
        body = re.sub(r"(\d)j\b", r"\1 j", body)  # an imaginary part: its number
        for m in NUM.finditer(body):
            s = m.group(0)
            x, t = abs(float(s)), tol(s) * (1 + 1e-9) + 1e-300
            checked += 1
            if not any(abs(j - x) <= t for j in jnums):
                bad.append("%s: %s (line '%s') is in the text only" % (cmd, s, l.strip()))
if bad:
    print("\n".join(bad[:10]))
    sys.exit(1)
print(checked)
PY
    then ok "$name: every number of eig/modes/compare/tf/trim/linearize text is in the JSON ($(cat "$TMPD/why") numbers)"
    else notok "$name: text and JSON agree" "$(cat "$TMPD/why")"; fi
done
finish
