#!/usr/bin/env bash
# The SOUP list from this build: gathers what the executables link (readelf's NEEDED, ldd),
# the packages owning the headers our own files include (<...>, resolved through the
# build's dependency files), their Debian versions (dpkg-query) and the minimum the .deb
# declares (dpkg-shlibdeps, as CPack computes the package's Depends), then checks them
# against docs/safety/soup.yaml and writes build/safety/soup.md. Fails when a chosen
# library or header package is in no entry of the table, or an entry is used by nothing.
#   scripts/check-soup.sh [BUILD_DIR]     (default: build; run by ctest as safety.soup)
set -euo pipefail
export LC_ALL=C  # one collation for sort
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build=$(realpath "${1:-$root/build}")
tool=$build/tools/safety/exorehab-safety
exes=("$build/app/gui/exorehab" "$build/app/cli/exorehab-cli")
for f in "$tool" "${exes[@]}"; do
    [[ -x $f ]] || { echo "check-soup: $f is missing: build first (scripts/build.sh)" >&2; exit 2; }
done
out=$build/safety
mkdir -p "$out"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# Libraries: "exe soname path" for every ldd line; "exe soname" for the direct ones (NEEDED).
: >"$work/ldd" && : >"$work/needed"
for exe in "${exes[@]}"; do
    name=$(basename "$exe")
    ldd "$exe" | awk -v e="$name" -v OFS='\t' '$2 == "=>" && $3 ~ /^\// { print e, $1, $3 }
        $1 ~ /^\// { n = split($1, p, "/"); print e, p[n], $1 }' >>"$work/ldd"
    readelf -d "$exe" | sed -n 's/.*(NEEDED).*Shared library: \[\(.*\)\]/\1/p' |
        awk -v e="$name" -v OFS='\t' '{ print e, $1 }' >>"$work/needed"
done

# Headers: each <...> our files include ("header file", one includer kept), and the system
# path it resolved to in this build (the compiler's dependency files list every header read).
find "$build" -name '*.o.d' -print0 | xargs -0 cat | tr ' \\' '\n\n' | grep '^/usr/' |
    sort -u >"$work/compiled"
(cd "$root" && git ls-files -z -- core hal db services ui app tests tools |
    grep -z -E '\.(h|hpp|cpp)$' |
    xargs -0 grep -H -E '^[[:space:]]*#[[:space:]]*include[[:space:]]*<[^>]+>') |
    sed -E 's/^([^:]+):[[:space:]]*#[[:space:]]*include[[:space:]]*<([^>]+)>.*/\2\t\1/' |
    sort -t $'\t' -u -k1,1 >"$work/includes"
awk -F'\t' -v OFS='\t' 'NR == FNR { paths[++n] = $0; known[$0] = 1; next }
    { h = $1; p = "?"
      if (("/usr/include/" h) in known) p = "/usr/include/" h
      else for (i = 1; i <= n; i++) {
          s = paths[i]
          if (length(s) > length(h) && substr(s, length(s) - length(h)) == "/" h) { p = s; break }
      }
      print h, p, $2 }' "$work/compiled" "$work/includes" >"$work/headers"

# Every path's owner in one dpkg -S (it is slow per call); merged /usr: both forms asked.
{ cut -f3 "$work/ldd"; cut -f2 "$work/headers"; } | grep -v '^?$' | sort -u |
    awk '{ print; if (sub(/^\/usr\/lib\//, "/lib/")) print; else if (sub(/^\/lib\//, "/usr/lib/")) print }' |
    xargs dpkg -S 2>/dev/null |
    sed -n 's/^\([^:,]*\)\(:[a-z0-9]*\)\?\(, [^:]*\)\?: \(\/.*\)$/\4\t\1/p' >"$work/owners" || true

# The facts (tools/safety/soup_facts.h).
awk -F'\t' -v OFS='\t' '
    function other(p) { if (p ~ /^\/usr\/lib\//) return substr(p, 5); if (p ~ /^\/lib\//) return "/usr" p; return p }
    function owner(p) { return p in own ? own[p] : (other(p) in own ? own[other(p)] : "?") }
    FILENAME == ARGV[1] { own[$1] = $2; next }
    FILENAME == ARGV[2] { path[$1 SUBSEP $2] = $3; print "ldd", $1, $2, $3, owner($3); next }
    FILENAME == ARGV[3] { k = $1 SUBSEP $2
                          if (k in path) print "needed", $1, $2, path[k], owner(path[k])
                          else print "needed", $1, $2, "?", "?"; next }
    { print "include", $1, $2, ($2 == "?" ? "?" : owner($2)), $3 }' \
    "$work/owners" "$work/ldd" "$work/needed" "$work/headers" >"$work/facts"
awk -F'\t' '$1 == "ldd" || $1 == "needed" { print $5 } $1 == "include" { print $4 }' \
    "$work/facts" | grep -v '^?$' | sort -u >"$work/packages"

# The .deb's Depends, as CPack computes them (a debian/control is all dpkg-shlibdeps needs);
# a virtual package (spdlog's libspdlog1.10-fmt9) is named by the package that provides it.
mkdir -p "$work/deb/debian" && touch "$work/deb/debian/control"
(cd "$work/deb" && dpkg-shlibdeps -O "${exes[@]/#/-e}" 2>/dev/null) |
    sed -n 's/^shlibs:Depends=//p' | tr ',|' '\n\n' | sed 's/^ *//' | grep . >"$work/depends"
dpkg-query -W -f='${Package}\t${Provides}\n' | awk -F'\t' -v OFS='\t' '$2 != "" {
    n = split($2, v, ", "); for (i = 1; i <= n; i++) { split(v[i], w, " "); print w[1], $1 } }' \
    >"$work/provides"
{
    echo "# scripts/check-soup.sh: the facts of $build (tools/safety/soup_facts.h)"
    cat "$work/facts"
    xargs -a "$work/packages" dpkg-query -W \
        -f='package\t${Package}\t${Version}\t${source:Package}\n' 2>/dev/null || true
    awk 'NR == FNR { split($0, f, "\t"); by[f[1]] = f[2]; next }
        { p = $1; c = substr($0, length($1) + 2); if (c == "") c = "(any version)"
          if (p in by) { c = c " as " p; p = by[p] }
          print "depends\t" p "\t" c }' "$work/provides" "$work/depends"
} >"$out/soup-facts.tsv"
exec "$tool" soup --table "$root/docs/safety/soup.yaml" --facts "$out/soup-facts.tsv" \
    --out "$out/soup.md"
