#!/usr/bin/env bash
# Install the Debian packages the suite and `eli bench asr` need, when missing (needs root):
#   espeak-ng, sox  - synthesized speech and noise for the speech tests, spoken replies
#   mbrola, mbrola-us1..3 - espeak-ng's diphone voices (mb-us1..3), made from recordings
#                      of people: the test and benchmark stand-in for a speaker. mbrola is
#                      in Debian's contrib component, the voices in non-free (their licence
#                      allows non-commercial use; the product itself never needs them).
#                      This script adds both components (same mirror and suite as the main
#                      sources) if the sources lack them.
#   virtuoso-opensource - Virtuoso 7, the second real SPARQL server the memory suite runs on
#                      (tools/virtuoso_serve.sh starts it; 16 s to install, 4-17 s to start here)
set -euo pipefail

DEBS=(espeak-ng sox libsox-fmt-all mbrola mbrola-us1 mbrola-us2 mbrola-us3 virtuoso-opensource)
MBROLA_SOURCES=/etc/apt/sources.list.d/eli-kg-mbrola.sources

missing=()
for deb in "${DEBS[@]}"; do
  dpkg-query -W -f='${Status}' "$deb" 2>/dev/null | grep -q "install ok installed" || missing+=("$deb")
done
[ ${#missing[@]} -eq 0 ] && exit 0

if [ "$(id -u)" != 0 ]; then
  echo "tools/install_debs.sh: need root to install: ${missing[*]}" >&2
  exit 1
fi

apt-get update -qq
# `apt-cache madison` lists only what the sources offer (not what dpkg already has).
if [ -z "$(apt-cache madison mbrola-us2)" ]; then
  . /etc/os-release
  mirror=$(awk '/^URIs:/ {print $2; exit}' /etc/apt/sources.list.d/debian.sources 2>/dev/null || true)
  cat > "$MBROLA_SOURCES" <<SOURCES
Types: deb
URIs: ${mirror:-http://deb.debian.org/debian}
Suites: ${VERSION_CODENAME}
Components: contrib non-free
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
SOURCES
  echo "tools/install_debs.sh: added Debian contrib and non-free ($MBROLA_SOURCES) for the MBROLA voices"
  apt-get update -qq
fi
DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}"
