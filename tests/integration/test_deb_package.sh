#!/usr/bin/env bash
# The Debian package (deploy/package.cmake) as a user gets it: cpack makes the .deb from this
# build; apt installs it, with the Depends it declares and nothing else, into a pristine
# Debian 12 root (debootstrap --variant=minbase); there, with no build tree and no source,
# quad_launch flies the installed paper scenario to convergence with the live dashboard on
# (its page read from /usr/share/quad-dds/web), and quad_figures draws the figures.
# Needs root (chroot, mounts) and debootstrap. The base root and apt's downloads are kept in
# QUAD_ROOT_CACHE (default /var/cache/quad-dds-test), with apt's downloads and package lists
# (renewed once a day), so that only the first run downloads much; the root itself is new on
# every run, so that the package's own Depends are all it gets.
source "$(dirname "$0")/../lib.sh"
[ "$(id -u)" = 0 ] || fail "needs root (chroot and mounts; run the suite as root, as CI does)"
command -v debootstrap > /dev/null || fail "needs debootstrap (deploy/setup.sh test installs it)"
build=$(dirname "$bin")
cache=${QUAD_ROOT_CACHE:-/var/cache/quad-dds-test}
root=$work/root

# Unmounts the root's file systems before lib.sh's cleanup removes the work folder; keeps it
# (and fails) when something is still mounted there, so that rm -rf never reaches /dev.
on_exit() {
  local rc=$?
  for m in var/lib/apt/lists var/cache/apt/archives dev/shm dev proc; do
    mountpoint -q "$root/$m" 2> /dev/null && umount "$root/$m"
  done
  if grep -q " $root/" /proc/mounts; then
    echo "FAIL: file systems still mounted under $root; $work kept" >&2
    trap - EXIT
    exit 1
  fi
  (exit $rc)
  cleanup
}
trap on_exit EXIT

# 1. The package, and what it says it is.
(cd "$build" && cpack -G DEB -B "$work/pkg") > "$work/cpack.log" 2>&1 ||
  fail "cpack -G DEB: $(tail -n 5 "$work/cpack.log")"
debs=("$work"/pkg/quad-dds_*.deb)
[ ${#debs[@]} = 1 ] && [ -f "${debs[0]}" ] || fail "cpack made no quad-dds_*.deb: $(ls "$work/pkg")"
deb=${debs[0]}
depends=$(dpkg-deb -f "$deb" Depends)
for p in libfastrtps2.9 libfastcdr1 libyaml-cpp0.7 gnuplot-nox python3 libjs-chart.js; do
  grep -q "\b$p\b" <<< "$depends" || fail "the package's Depends lack $p: $depends"
done
contents=$(dpkg-deb -c "$deb")
for f in ./usr/bin/quad_launch ./usr/bin/quad_plant ./usr/bin/quad_figures \
  ./usr/share/quad-dds/quad_qos.xml ./usr/share/quad-dds/web/index.html \
  ./usr/share/quad-dds/scenarios/paper.yaml ./usr/share/quad-dds/figures/figures.gp \
  ./usr/share/quad-dds/security/make_security.sh ./usr/share/doc/quad-dds/README.md \
  ./usr/share/doc/quad-dds/copyright; do
  grep -q " $f\$" <<< "$contents" || fail "the package has no $f"
done
# Every image README.md and docs/*.md show is in the package where their links point.
mkdir -p "$work/unpacked" && dpkg-deb -x "$deb" "$work/unpacked"
doc=$work/unpacked/usr/share/doc/quad-dds
missing=$(python3 - "$doc" <<'PY'
import pathlib, re, sys
doc = pathlib.Path(sys.argv[1])
for md in [doc / "README.md", *sorted((doc / "docs").glob("*.md"))]:
    for link in re.findall(r"!\[[^\]]*\]\(([^)\s]+)\)", md.read_text()):
        if "://" not in link and not (md.parent / link).is_file():
            print(f"{md.relative_to(doc)} -> {link}")
PY
)
[ -z "$missing" ] || fail "images the package's docs link to are missing: $missing"
head -1 "$doc/copyright" | grep -q "^Format: https://www.debian.org/doc/packaging-manuals/copyright-format/1.0/" ||
  fail "the copyright file is not DEP-5"
if grep -q "/usr/bin/test_" <<< "$contents"; then fail "the package carries test programs"; fi
pass "$(basename "$deb"): Depends: $depends"

# 2. A pristine Debian 12 root, from the cache or made once (from this machine's mirror).
mkdir -p "$cache/apt-archives/partial" "$cache/apt-lists/partial"
base=$cache/debian12-minbase.tar
if [ ! -f "$base" ]; then
  mirror=$(awk '/^URIs:/ {print $2; exit}' /etc/apt/sources.list.d/debian.sources 2> /dev/null || true)
  mirror=${mirror:-http://deb.debian.org/debian}
  echo "making a Debian 12 root with debootstrap from $mirror (once; kept in $base)"
  debootstrap --variant=minbase bookworm "$work/base" "$mirror" > "$work/debootstrap.log" 2>&1 ||
    fail "debootstrap: $(tail -n 5 "$work/debootstrap.log")"
  tar -C "$work/base" -cf "$base.part" . && mv "$base.part" "$base"
  rm -rf "$work/base"
fi
mkdir "$root"
tar -C "$root" -xf "$base"
# The same package sources as this machine (the .deb was built against their versions).
if [ -f /etc/apt/sources.list.d/debian.sources ]; then
  cp /etc/apt/sources.list.d/debian.sources "$root/etc/apt/sources.list.d/"
  rm -f "$root/etc/apt/sources.list"
fi
cp /etc/resolv.conf "$root/etc/resolv.conf" 2> /dev/null || true
mount -t proc proc "$root/proc"
mount --bind /dev "$root/dev"
mount -t tmpfs tmpfs "$root/dev/shm"
mount --bind "$cache/apt-archives" "$root/var/cache/apt/archives"
mount --bind "$cache/apt-lists" "$root/var/lib/apt/lists"
[ ! -e "$root/usr/bin/quad_launch" ] || fail "the pristine root already has quad_launch"

# 3. apt installs the package and its Depends (no Recommends).
cp "$deb" "$root/tmp/"
# (--force-unsafe-io: dpkg without an fsync per file, a throwaway root.)
in_root() { chroot "$root" /usr/bin/env -i PATH=/usr/sbin:/usr/bin:/sbin:/bin HOME=/root LANG=C.UTF-8 "$@"; }
update="apt-get update -qq &&"
[ -z "$(find "$cache/apt-lists" -maxdepth 1 -name '*_Packages*' -mmin -1440)" ] || update=""
in_root /bin/bash -c "$update DEBIAN_FRONTEND=noninteractive apt-get install -y -qq \
  -o Dpkg::Options::=--force-unsafe-io --no-install-recommends /tmp/$(basename "$deb")" > "$work/apt.log" 2>&1 ||
  fail "apt-get install of the package: $(tail -n 8 "$work/apt.log")"
pass "installed with apt-get into a minbase Debian 12 root"
for p in quad_launch quad_plant quad_observer quad_position quad_attitude quad_recorder quadctl \
  quad_reference quad_mcap_csv quad_replay quad_figures; do
  v=$(in_root "$p" --version 2>&1) || fail "$p --version (installed): $v"
  grep -q "quad_dds" <<< "$v" || fail "$p --version says '$v'"
done
pass "every installed program answers --version"

# 4. The installed paper scenario, flown by the installed programs, to convergence (exit 0),
#    with the dashboard's page served from the installed data folder.
port=$((20000 + domain))
set +e
in_root /bin/bash -c "cd /tmp && quad_launch -s /usr/share/quad-dds/scenarios/paper.yaml \
  --out /tmp/paper -D $domain --http $port" > "$work/flight.log" 2>&1
rc=$?
set -e
[ $rc = $EXIT_OK ] || fail "quad_launch in the root exited $rc: $(grep -v RTPS_ "$work/flight.log" | tail -n 8)"
run=$root/tmp/paper
converged "$run" 1 0.01 --err-p-obs 1e-3
for f in vehicle_0.csv run.mcap links.csv; do [ -s "$run/$f" ] || fail "the installed run left no $f"; done
n=$(ls "$run"/figures/*.png 2> /dev/null | wc -l)
[ "$n" -ge 5 ] || fail "quad_figures drew $n figures in the root (5 expected)"
pass "the installed programs flew /usr/share/quad-dds/scenarios/paper.yaml and drew $n figures"
