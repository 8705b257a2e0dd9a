#!/usr/bin/env bash
# Starts lcm-spy with concord's message types, so that every concord channel is decoded. The
# packaged /usr/bin/lcm-spy cannot be used: it passes -Xincgc, which Java 17 rejects, and it knows
# only the types on its classpath. See docs/lcm_spy.md.
set -uo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
readonly root
readonly me=concord_lcm_spy
readonly lcm_jar=${CONCORD_LCM_JAR:-/usr/share/java/lcm.jar}
readonly jchart_jar=${CONCORD_JCHART2D_JAR:-/usr/share/java/jchart2d.jar}

usage() {
  cat <<EOF
usage: tools/lcm_spy.sh [--run RUN_DIR | --lcm-url URL] [--build-dir DIR] [--help]

Starts lcm-spy (lcm.spy.Spy from lcm.jar) on Java 17 with concord's generated LCM types
(DIR/lcmtypes/concord_lcmtypes.jar) on the classpath, so that every concord channel is decoded.
Before starting it checks that the jar holds one concord type per lcmtypes/*.lcm file and prints
how many it found. It runs in the foreground until its window is closed (or Ctrl-C).

  --run RUN_DIR    listen to that run of tools/launch.sh: the URL in RUN_DIR/lcm_url (each
                   launch picks a port of its own and writes it there)
  --lcm-url URL    default: \$LCM_DEFAULT_URL, else udpm://239.255.76.67:7667?ttl=0
  --build-dir DIR  the build tree holding lcmtypes/concord_lcmtypes.jar
                   (default: \$CONCORD_BUILD_DIR, else <repo>/build; installed:
                   <prefix>/share/concord)
  --help           this text

Needs an X display (\$DISPLAY; e.g. xvfb-run for a headless machine) and the Debian packages
liblcm-java, libjchart2d-java and a Java runtime with its GUI part (default-jre, not only
default-jre-headless). Replay a recorded run into it with
  lcm-logplayer --lcm-url=URL runs/<run>/lcm.log
Exit status: lcm-spy's; 2 on bad usage or when something it needs is missing.
EOF
}

die_usage() {
  echo "$me: $*" >&2
  echo "(tools/lcm_spy.sh --help for usage)" >&2
  exit 2
}
die() {
  echo "$me: $*" >&2
  exit 2
}

# ---- command line -------------------------------------------------------------------------------
url=${LCM_DEFAULT_URL:-}
[[ -n $url ]] || url='udpm://239.255.76.67:7667?ttl=0'
build=${CONCORD_BUILD_DIR:-$root/build}
# Installed (docs/install.md): <prefix>/share/concord/lcmtypes holds the .lcm files and the jar.
[[ -z ${CONCORD_BUILD_DIR:-} && -f $root/tools/install_layout.sh ]] && build=$root
while (($# > 0)); do
  opt=$1
  shift
  has_value=0
  if [[ $opt == --*=* ]]; then
    value=${opt#*=}
    opt=${opt%%=*}
    has_value=1
  fi
  case $opt in
    --lcm-url | --build-dir | --run)
      if ((!has_value)); then
        (($# > 0)) || die_usage "$opt needs a value"
        value=$1
        shift
      fi
      ;;
    --help | -h)
      ((has_value)) && die_usage "$opt takes no value"
      usage
      exit 0
      ;;
    *) die_usage "unknown argument '$opt'" ;;
  esac
  case $opt in
    --lcm-url) url=$value ;;
    --build-dir) build=$value ;;
    --run)
      [[ -s $value/lcm_url ]] || die_usage "--run $value: no lcm_url in it (not a run directory of tools/launch.sh?)"
      url=$(head -n 1 "$value/lcm_url")
      ;;
  esac
done
[[ -n $url ]] || die_usage "--lcm-url: empty URL"
[[ -n $build ]] || die_usage "--build-dir: empty directory name"

# ---- what lcm-spy needs -------------------------------------------------------------------------
java_exe=$(command -v java) ||
  die "java not found: install a Java runtime (Debian package default-jre; tools/setup.sh installs it)"
# lcm-spy is a Swing program: the headless runtime has no X11 toolkit (libawt_xawt.so).
java_home=$(dirname "$(dirname "$(readlink -f "$java_exe")")")
if [[ ! -e $java_home/lib/libawt_xawt.so ]]; then
  die "$java_home is a headless Java runtime (no lib/libawt_xawt.so): lcm-spy needs its GUI part (Debian package default-jre or openjdk-17-jre)"
fi
[[ -r $lcm_jar ]] || die "$lcm_jar not found (Debian package liblcm-java; tools/setup.sh installs it)"
[[ -r $jchart_jar ]] || die "$jchart_jar not found (Debian package libjchart2d-java; tools/setup.sh installs it)"
types_jar=$build/lcmtypes/concord_lcmtypes.jar
if [[ ! -r $types_jar ]]; then
  die "$types_jar not found: the build must run first (tools/build.sh, or --build-dir DIR / CONCORD_BUILD_DIR for another build tree; the jar needs javac and jar from default-jdk-headless at configure time)"
fi
types_jar=$(cd "$(dirname "$types_jar")" && pwd)/$(basename "$types_jar")

# ---- the types: one concord/<struct>.class per lcmtypes/*.lcm -----------------------------------
if command -v jar >/dev/null; then
  listing=$(jar tf "$types_jar") || die "cannot list $types_jar (jar tf failed): rebuild it"
elif command -v unzip >/dev/null; then
  listing=$(unzip -Z1 "$types_jar") || die "cannot list $types_jar (unzip failed): rebuild it"
else
  die "neither jar (default-jdk-headless) nor unzip (unzip) is installed: cannot list $types_jar"
fi
mapfile -t jar_types < <(printf '%s\n' "$listing" | sed -n 's:^concord/\([A-Za-z0-9_]*_t\)\.class$:\1:p' | sort)

lcm_files=("$root"/lcmtypes/*.lcm)
[[ -e ${lcm_files[0]} ]] || die "no $root/lcmtypes/*.lcm files"
missing=()
for f in "${lcm_files[@]}"; do
  # The struct a file declares (comments stripped), e.g. "struct robot_state_t".
  s=$(sed 's://.*$::' "$f" | sed -n 's/^[[:space:]]*struct[[:space:]]\{1,\}\([A-Za-z0-9_]*\).*/\1/p' | head -n 1)
  [[ -n $s ]] || s=$(basename "$f" .lcm)_t
  # Not `printf | grep -q`: grep exits at the first match, printf may then die of SIGPIPE, and
  # under pipefail a type that is there counted as missing (a flaky CI failure).
  found=0
  for t in "${jar_types[@]}"; do [[ $t == "$s" ]] && found=1; done
  ((found)) || missing+=("$s ($(basename "$f"))")
done
echo "$me: found ${#jar_types[@]} concord types in $types_jar: ${jar_types[*]}"
if ((${#missing[@]} > 0)); then
  die "the jar lacks ${#missing[@]} of the ${#lcm_files[@]} types of lcmtypes/: ${missing[*]}; rebuild (tools/build.sh)"
fi
if ((${#jar_types[@]} != ${#lcm_files[@]})); then
  die "${#jar_types[@]} concord types in the jar but ${#lcm_files[@]} lcmtypes/*.lcm files: the jar is stale, rebuild (tools/build.sh)"
fi
echo "$me: ${#jar_types[@]} types = ${#lcm_files[@]} lcmtypes/*.lcm files: every concord channel decodes"
for f in "${lcm_files[@]}"; do
  [[ $f -nt $types_jar ]] && echo "$me: warning: $(basename "$f") is newer than the jar: rebuild (tools/build.sh)" >&2
done

[[ -n ${DISPLAY:-} ]] ||
  die "no X display (DISPLAY is not set): run it on a desktop, over ssh -X, or under xvfb-run"

# ---- start --------------------------------------------------------------------------------------
classpath=$lcm_jar:$jchart_jar:$types_jar
echo "$me: lcm-spy on $url"
echo "$me: java -cp $classpath lcm.spy.Spy --lcm-url=$url"
# The packaged launcher's options without -Xincgc (removed in Java 9). lcm-spy also looks for types in
# the jars and folders of $CLASSPATH, if set.
exec "$java_exe" -server -Djava.net.preferIPv4Stack=true -Xmx256m -Xms64m -ea \
  -cp "$classpath" lcm.spy.Spy --lcm-url="$url"
