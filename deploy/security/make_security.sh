#!/usr/bin/env bash
# DDS Security for a run: a certificate authority, one identity per role, the governance
# document and one permissions document per role, all signed by the CA.
#   deploy/security/make_security.sh OUT_DIR [--days N] [--data-protection KIND]
#     --days N                 validity of the certificates and permissions (default 365)
#     --data-protection KIND   each topic's payload: ENCRYPT (default), SIGN or NONE
# Roles: plant, observer, position, attitude, recorder (the monitor), launcher (missions and
# the fault table), quadctl. Each role may publish only its own topics (roles.txt beside this
# script: only the attitude controller writes actuator, only the plant measurement and
# truth; the monitor writes only its flow control, its start-up notice and the dashboard's
# fault commands, and reads the rest); everything else is denied. Governance: no
# unauthenticated participant joins, join access control on, every RTPS message protected
# whole (AES-GCM: discovery, liveliness, heartbeats and data alike), every topic's data
# encrypted as well, read and write access control on every topic. The whole-message key is
# the sending participant's, held by every participant it authenticated with; the payload key
# is the writer's, held only by the readers allowed to read its topic. --data-protection NONE
# drops that second layer: the data stays encrypted on the wire (inside the whole message),
# but any authenticated participant that captures it can read it; secure lock-step runs are
# faster (docs/operations.md, "Security"). (Fast DDS 2.9 sometimes
# never completes a handshake between two participants, with or without whole-message
# protection; the launcher's start-up retries cover it.) Turn it on for a run with
# `security: OUT_DIR` in the scenario, or `quad_launch --security OUT_DIR`.
# Writes OUT_DIR/ca.{key,cert}.pem, ROLE.{key,cert}.pem, governance.{xml,smime},
# ROLE_permissions.{xml,smime}. Keys are EC prime256v1, unencrypted (mode 600).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
out="" days=365 data_protection=ENCRYPT
value() {  # value "$@": exit 2 when the option in $1 has no value after it
  [ $# -ge 2 ] || { echo "make_security.sh: $1 needs a value (see --help)" >&2; exit 2; }
}
while [ $# -gt 0 ]; do
  case "$1" in
    -h|--help) sed -n '2,24p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    --days) value "$@"; days=$2; shift 2
      [[ "$days" =~ ^[1-9][0-9]*$ ]] || { echo "make_security.sh: --days '$days': a positive whole number" >&2; exit 2; } ;;
    --data-protection) value "$@"; data_protection=$2; shift 2
      [[ "$data_protection" =~ ^(ENCRYPT|SIGN|NONE)$ ]] || { echo "make_security.sh: --data-protection '$data_protection': ENCRYPT, SIGN or NONE" >&2; exit 2; } ;;
    -*) echo "make_security.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
    *) [ -z "$out" ] || { echo "make_security.sh: one OUT_DIR only" >&2; exit 2; }; out=$1; shift ;;
  esac
done
[ -n "$out" ] || { echo "make_security.sh: OUT_DIR missing (see --help)" >&2; exit 2; }
command -v openssl > /dev/null || { echo "make_security.sh: openssl missing (deploy/setup.sh installs it)" >&2; exit 2; }
mkdir -p "$out"
umask 077
cd "$out"
openssl ecparam -name prime256v1 -genkey -noout -out ca.key.pem 2> /dev/null
openssl req -x509 -new -key ca.key.pem -out ca.cert.pem -days "$days" -subj "/CN=quad-dds CA" -sha256
not_before=$(date -u +%Y-%m-%dT%H:%M:%S)
not_after=$(date -u -d "+$days days" +%Y-%m-%dT%H:%M:%S)
topics() {  # topics LIST: <topic> elements
  local t; for t in $1; do printf '            <topic>%s</topic>\n' "$t"; done
}
while read -r role pub sub; do
  [ -z "$role" ] || [ "${role:0:1}" = "#" ] && continue
  openssl ecparam -name prime256v1 -genkey -noout -out "$role.key.pem" 2> /dev/null
  openssl req -new -key "$role.key.pem" -out "$role.csr" -subj "/CN=quad-$role" -sha256
  openssl x509 -req -in "$role.csr" -CA ca.cert.pem -CAkey ca.key.pem -CAcreateserial \
    -out "$role.cert.pem" -days "$days" -sha256 2> /dev/null
  rm -f "$role.csr"
  cat > "${role}_permissions.xml" <<XML
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-Security/20170801/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="quad-$role">
      <subject_name>CN=quad-$role</subject_name>
      <validity><not_before>$not_before</not_before><not_after>$not_after</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>232</max></id_range></domains>
        <publish>
          <topics>
$(topics "${pub//,/ }")
          </topics>
          <partitions><partition>quad.*</partition></partitions>
        </publish>
        <subscribe>
          <topics>
$(topics "${sub//,/ }")
          </topics>
          <partitions><partition>quad.*</partition></partitions>
        </subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
XML
  openssl smime -sign -in "${role}_permissions.xml" -text -out "${role}_permissions.smime" \
    -signer ca.cert.pem -inkey ca.key.pem
done < "$here/roles.txt"
cat > governance.xml <<XML
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-Security/20170801/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>0</min><max>232</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>ENCRYPT</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>NONE</metadata_protection_kind>
          <data_protection_kind>$data_protection</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
XML
openssl smime -sign -in governance.xml -text -out governance.smime -signer ca.cert.pem -inkey ca.key.pem
rm -f ca.cert.srl
echo "make_security.sh: CA, $(grep -cv '^#\|^$' "$here/roles.txt") identities, governance (topic data: $data_protection) and permissions in $out (valid $days days)"
