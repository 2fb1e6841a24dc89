#!/bin/sh
# make-pki.sh: the files DDS-Security needs for one house, made with openssl.
#
#   make-pki.sh DIR [zones...]        on the gateway: the house (CA, governance, identities
#                                     edge-<zone> for every zone, trainer, dash, sim)
#   make-pki.sh request DIR ZONE      on a device: its key and a signing request for edge-ZONE;
#                                     the key never leaves DIR, only DIR/edge-ZONE.csr does
#   make-pki.sh sign DIR CSR OUT      on the gateway: signs the request with the house's CA into
#                                     OUT, what the device needs and nothing secret
#   make-pki.sh install DIR FROM      on the device: FROM (sign's OUT) into DIR beside its key
#   make-pki.sh revoke DIR IDENTITY   on the gateway: DIR/crl.pem lists IDENTITY's certificate;
#                                     copy crl.pem to every host (core/dds/security.h reads it)
#
# The layout (core/dds/security.h reads it):
#   DIR/ca.cert.pem              the house's CA: identity CA and permissions CA in one
#   DIR/ca-private/              the CA's key and revocation database: never copied to a device
#   DIR/governance.p7s           what the domain protects (signed by the CA)
#   DIR/crl.pem                  revoked identities (after the first revoke)
#   DIR/<identity>/cert.pem key.pem permissions.p7s
#
# Roles (the permissions below): an edge agent publishes ZoneState, Setpoint, Transition,
# TrainRequest and AgentStatus, and reads ZoneState, ModelUpdate, BookWatermark and
# TrainRefusal, in its own zone's partition only; the trainer alone publishes ModelUpdate,
# BookWatermark and TrainRefusal; the dashboard publishes nothing; the simulator publishes
# ZoneState for every zone of the house. The trainer, the dashboard and the simulator read every
# plugtherm topic of every zone. Partitions are zone ids (core/dds/security.h).
#
# Zones default to z1 z2 z3. An existing CA in DIR is kept (adding a zone signs its identity
# with the same CA); identities and documents are made again, which is also how they are
# renewed: certificates and permissions last PLUGTHERM_PKI_MONTHS (12) months, the CA 10 years.
# Keys are EC P-256, which Fast DDS 2.9's builtin.PKI-DH accepts.
set -euf  # -f: no globbing, "*" is a partition name here
umask 077  # before anything is made: every key is born private

ORG=plugtherm
MONTHS=${PLUGTHERM_PKI_MONTHS:-12}
case $MONTHS in
  ''|*[!0-9]*) echo "make-pki.sh: PLUGTHERM_PKI_MONTHS '$MONTHS' must be a number of months (1..120)" >&2; exit 2 ;;
esac
[ "$MONTHS" -ge 1 ] && [ "$MONTHS" -le 120 ] || { echo "make-pki.sh: PLUGTHERM_PKI_MONTHS '$MONTHS' must be 1..120" >&2; exit 2; }
CA_DAYS=3650

usage() {
  echo "usage: make-pki.sh DIR [zones...] | request DIR ZONE | sign DIR CSR OUT | install DIR FROM | revoke DIR IDENTITY" >&2
  exit 2
}
fail() { echo "make-pki.sh: $*" >&2; exit 1; }

check_zone() {  # the zone id rule of core/util/zone_id.h, so that a partition name is always a zone id
  case $1 in
    ''|*[!A-Za-z0-9_.-]*) echo "make-pki.sh: zone id '$1' must be letters, digits, '_', '.' or '-'" >&2; exit 2 ;;
  esac
  [ ${#1} -le 64 ] || { echo "make-pki.sh: zone id '$1' is longer than 64 characters" >&2; exit 2; }
}

# The validity of a certificate and of its permissions: from a day early (clocks differ) to
# MONTHS months from now.
NOT_BEFORE=$(date -u -d "-1 day" +%Y-%m-%dT%H:%M:%S)
NOT_AFTER=$(date -u -d "+$MONTHS months" +%Y-%m-%dT%H:%M:%S)
DAYS=$(( ($(date -u -d "+$MONTHS months" +%s) - $(date -u +%s)) / 86400 ))

paths() {  # DIR: the CA's files
  CA_CERT=$1/ca.cert.pem
  PRIVATE=$1/ca-private
  CA_KEY=$PRIVATE/ca.key.pem
}

ensure_ca() {  # DIR: the house's CA, made once
  mkdir -p "$1" "$PRIVATE"
  # A CA made by an older make-pki.sh kept its key beside the certificate: move it out of reach.
  if [ -f "$1/ca.key.pem" ] && [ ! -f "$CA_KEY" ]; then mv "$1/ca.key.pem" "$CA_KEY"; fi
  if [ ! -f "$CA_CERT" ] || [ ! -f "$CA_KEY" ]; then
    openssl ecparam -name prime256v1 -genkey -noout -out "$CA_KEY"
    openssl req -x509 -new -key "$CA_KEY" -sha256 -days "$CA_DAYS" -subj "/O=$ORG/CN=plugtherm house CA" \
      -addext "basicConstraints=critical,CA:TRUE" -addext "keyUsage=critical,digitalSignature,keyCertSign,cRLSign" -out "$CA_CERT"
  fi
}

need_ca() {  # DIR: the CA must be here (sign, revoke: on the gateway)
  [ -f "$CA_CERT" ] && [ -f "$CA_KEY" ] || fail "no house CA in $1 ($CA_KEY): run make-pki.sh $1 on the gateway first"
}

smime_sign() {  # in.xml out.p7s: S/MIME clear-signed by the CA, as Access-Permissions reads it
  openssl smime -sign -text -in "$1" -out "$2" -signer "$CA_CERT" -inkey "$CA_KEY"
}

new_key_and_request() {  # name key.pem request: a new key for identity `name` and its signing request
  mkdir -p "$(dirname "$2")"
  openssl ecparam -name prime256v1 -genkey -noout -out "$2"
  openssl req -new -key "$2" -subj "/O=$ORG/CN=$1" -out "$3"
}

sign_request() {  # csr cert.pem: a certificate for the request, from the house's CA
  ext=$(mktemp)
  printf 'basicConstraints=CA:FALSE\nkeyUsage=critical,digitalSignature,keyAgreement\n' > "$ext"
  # A random serial: revocation names a certificate by it.
  openssl x509 -req -in "$1" -CA "$CA_CERT" -CAkey "$CA_KEY" -set_serial "0x$(openssl rand -hex 16)" -sha256 \
    -days "$DAYS" -extfile "$ext" -out "$2" 2>/dev/null
  rm -f "$ext"
}

identity() {  # DIR name: key and CA-signed certificate in DIR/name
  csr=$(mktemp)
  new_key_and_request "$2" "$1/$2/key.pem" "$csr"
  sign_request "$csr" "$1/$2/cert.pem"
  rm -f "$csr"
}

subject_of() {  # cert.pem: its subject as Fast DDS compares it (RFC 2253)
  openssl x509 -in "$1" -noout -subject -nameopt RFC2253 | sed 's/^subject=//'
}

topics_xml() {  # topic names (without the plugtherm/ prefix of core/dds/topics.h)
  for t in "$@"; do printf '            <topic>plugtherm/%s</topic>\n' "$t"; done
}
partitions_xml() {
  for p in "$@"; do printf '            <partition>%s</partition>\n' "$p"; done
}
rule_xml() {  # publish|subscribe "topics" "partitions"
  [ -n "$2" ] || return 0
  echo "        <$1>"
  echo "          <topics>"; topics_xml $2; echo "          </topics>"
  echo "          <partitions>"; partitions_xml $3; echo "          </partitions>"
  echo "        </$1>"
}

ALL_TOPICS="zone_state setpoint transition train_request train_refusal model_update agent_status book_watermark"
EDGE_PUBLISHES="zone_state setpoint transition train_request agent_status"
EDGE_READS="zone_state model_update book_watermark train_refusal"

# permissions DIR NAME "published topics" "partitions" "read topics" "partitions": the grant of
# one identity; a grant without topics on a side has no rule for it, so the default denies it.
permissions() {
  d=$1/$2
  {
    cat <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="$2">
      <subject_name>$(subject_of "$d/cert.pem")</subject_name>
      <validity>
        <not_before>$NOT_BEFORE</not_before>
        <not_after>$NOT_AFTER</not_after>
      </validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>232</max></id_range></domains>
EOF
    rule_xml publish "$3" "$4"
    rule_xml subscribe "$5" "$6"
    cat <<EOF
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
EOF
  } > "$d/permissions.xml"
  smime_sign "$d/permissions.xml" "$d/permissions.p7s"
}
edge_permissions() {  # DIR zone
  permissions "$1" "edge-$2" "$EDGE_PUBLISHES" "$2" "$EDGE_READS" "$2"
}

# Governance: no unauthenticated participant, discovery and liveliness encrypted, and every
# plugtherm topic's data and metadata encrypted (AES-GCM, which also authenticates: "signed").
governance() {  # DIR
  cat > "$1/governance.xml" <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>0</min><max>232</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>plugtherm/*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
EOF
  smime_sign "$1/governance.xml" "$1/governance.p7s"
}

make_house() {  # DIR zones...
  dir=$1; shift
  [ $# -ge 1 ] || set -- z1 z2 z3
  for z in "$@"; do check_zone "$z"; done
  paths "$dir"; ensure_ca "$dir"; governance "$dir"
  for z in "$@"; do
    identity "$dir" "edge-$z"
    edge_permissions "$dir" "$z"
  done
  identity "$dir" trainer
  permissions "$dir" trainer "model_update book_watermark train_refusal" "*" "$ALL_TOPICS" "*"
  identity "$dir" dash
  permissions "$dir" dash "" "" "$ALL_TOPICS" "*"
  identity "$dir" sim
  permissions "$dir" sim "zone_state" "$*" "$ALL_TOPICS" "*"
  # Renewed with the certificates, so the list never expires before them.
  if [ -f "$PRIVATE/crl-db/ca.cnf" ]; then write_crl "$dir"; fi
  give_to_service_user "$dir"
  echo "make-pki.sh: CA, governance and identities edge-{$(echo "$*" | tr ' ' ,)}, trainer, dash, sim in $dir" \
       "(valid $MONTHS months; the CA's key is in $PRIVATE: keep it off the devices)"
}

request() {  # DIR ZONE: the new key waits in key.pem.new, so a renewal leaves the running
  # identity whole until install puts the new certificate and key in place together
  check_zone "$2"
  d=$1/edge-$2
  new_key_and_request "edge-$2" "$d/key.pem.new" "$1/edge-$2.csr"
  echo "make-pki.sh: key $d/key.pem.new (stays here); take $1/edge-$2.csr to the gateway:" \
       "make-pki.sh sign HOUSE_DIR edge-$2.csr OUT"
}

sign() {  # DIR CSR OUT
  paths "$1"; need_ca "$1"
  openssl req -in "$2" -noout -verify 2>/dev/null || fail "$2 is not a signed certificate request"
  subject=$(openssl req -in "$2" -noout -subject -nameopt RFC2253 | sed 's/^subject=//')
  zone=${subject#CN=edge-}; zone=${zone%,O=$ORG}
  [ "$subject" = "CN=edge-$zone,O=$ORG" ] || fail "$2 asks for '$subject'; only an edge agent's 'CN=edge-<zone>,O=$ORG' is signed"
  check_zone "$zone"
  mkdir -p "$1/edge-$zone" "$3/edge-$zone"
  sign_request "$2" "$1/edge-$zone/cert.pem"
  edge_permissions "$1" "$zone"
  [ -f "$1/governance.p7s" ] || governance "$1"
  cp "$1/edge-$zone/cert.pem" "$1/edge-$zone/permissions.p7s" "$3/edge-$zone/"
  cp "$CA_CERT" "$1/governance.p7s" "$3/"
  # A list as long-lived as the new certificate (copy it to the other hosts too).
  if [ -f "$PRIVATE/crl-db/ca.cnf" ]; then write_crl "$1"; fi
  if [ -f "$1/crl.pem" ]; then cp "$1/crl.pem" "$3/"; fi
  echo "make-pki.sh: signed edge-$zone for $MONTHS months; take $3 to the device: make-pki.sh install DIR $3"
}

install_bundle() {  # DIR FROM
  [ -f "$2/ca.cert.pem" ] && [ -f "$2/governance.p7s" ] || fail "$2 holds no signed identity (make-pki.sh sign makes it)"
  [ ! -e "$2/ca-private" ] || fail "$2 holds the CA's private key: it must not go onto a device"
  set +f
  ids=$(ls -d "$2"/edge-* 2>/dev/null || true)
  set -f
  [ -n "$ids" ] || fail "$2 holds no edge identity"
  for id in $ids; do
    name=${id##*/}
    key=$1/$name/key.pem.new
    [ -f "$key" ] || key=$1/$name/key.pem
    [ -f "$key" ] || fail "no key for $name in $1: run make-pki.sh request there first"
    openssl x509 -in "$id/cert.pem" -noout -pubkey > "$1/$name/.cert.pub"
    openssl pkey -in "$key" -pubout > "$1/$name/.key.pub"
    cmp -s "$1/$name/.cert.pub" "$1/$name/.key.pub" || { rm -f "$1/$name/.cert.pub" "$1/$name/.key.pub"; fail "$name's certificate is not for the key in $1"; }
    rm -f "$1/$name/.cert.pub" "$1/$name/.key.pub" "$1/$name.csr"
    cp "$id/cert.pem" "$id/permissions.p7s" "$1/$name/"
    if [ "$key" != "$1/$name/key.pem" ]; then mv "$key" "$1/$name/key.pem"; fi
  done
  cp "$2/ca.cert.pem" "$2/governance.p7s" "$1/"
  if [ -f "$2/crl.pem" ]; then cp "$2/crl.pem" "$1/"; fi
  paths "$1"; give_to_service_user "$1"
  echo "make-pki.sh: installed $(echo "$ids" | sed 's#.*/##' | tr '\n' ' ')into $1"
}

give_to_service_user() {  # DIR: the packaged units run as the system user plugtherm, which must
  # own the keys it reads; the CA's key stays root's
  if [ "$(id -u)" -eq 0 ] && id plugtherm >/dev/null 2>&1; then
    chown plugtherm: "$1"
    set +f
    for f in "$1"/*; do
      [ "$f" = "$PRIVATE" ] || chown -R plugtherm: "$f"
    done
    set -f
  fi
}

write_crl() {  # DIR: DIR/crl.pem from the revocation database, valid as long as a new certificate
  openssl ca -batch -config "$PRIVATE/crl-db/ca.cnf" -cert "$CA_CERT" -keyfile "$CA_KEY" -gencrl -crldays "$DAYS" \
    -out "$1/crl.pem" 2>/dev/null ||
    fail "openssl could not write $1/crl.pem"
  chmod 644 "$1/crl.pem"
}

revoke() {  # DIR IDENTITY
  paths "$1"; need_ca "$1"
  cert=$1/$2/cert.pem
  [ -f "$cert" ] || fail "no certificate of '$2' in $1"
  db=$PRIVATE/crl-db
  mkdir -p "$db"
  [ -f "$db/index.txt" ] || : > "$db/index.txt"
  [ -f "$db/crlnumber" ] || echo 01 > "$db/crlnumber"
  cat > "$db/ca.cnf" <<CNF
[ca]
default_ca = house
[house]
database = $db/index.txt
crlnumber = $db/crlnumber
default_md = sha256
default_crl_days = $DAYS
CNF
  serial=$(openssl x509 -in "$cert" -noout -serial | sed 's/^serial=//')
  # Revoked before: only the list is written again.
  if ! grep -q "	$serial	" "$db/index.txt"; then
    openssl ca -batch -config "$db/ca.cnf" -cert "$CA_CERT" -keyfile "$CA_KEY" -revoke "$cert" 2>/dev/null ||
      fail "openssl could not revoke $cert"
  fi
  write_crl "$1"
  echo "make-pki.sh: revoked $2; copy $1/crl.pem into the security folder of every host (valid $DAYS days," \
       "as the certificates signed now; a house run, sign or revoke writes it again)"
}

[ $# -ge 1 ] || usage
case $1 in
  request) [ $# -eq 3 ] || usage; request "$2" "$3" ;;
  sign) [ $# -eq 4 ] || usage; sign "$2" "$3" "$4" ;;
  install) [ $# -eq 3 ] || usage; install_bundle "$2" "$3" ;;
  revoke) [ $# -eq 3 ] || usage; revoke "$2" "$3" ;;
  -*) usage ;;
  *) make_house "$@" ;;
esac
