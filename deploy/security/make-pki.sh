#!/bin/sh
# make-pki.sh DIR [zones...]: the files DDS-Security needs for one house, made with openssl.
#
#   DIR/ca.cert.pem ca.key.pem   the house's CA: identity CA and permissions CA in one
#   DIR/governance.p7s           what the domain protects (signed by the CA)
#   DIR/<identity>/cert.pem key.pem permissions.p7s
#                                one identity per participant: edge-<zone> for every zone,
#                                trainer, dash, sim (core/dds/security.h reads this layout)
#
# Roles (the permissions below): an edge agent publishes ZoneState, Setpoint, Transition,
# TrainRequest and AgentStatus in its own zone's partition only; the trainer alone publishes
# ModelUpdate, BookWatermark and TrainRefusal; the dashboard publishes nothing; the simulator
# publishes ZoneState for every zone of the house. Everyone may subscribe to every plugtherm
# topic. Writers are scoped by DDS partition, one per zone id (core/dds/security.h).
#
# Zones default to z1 z2 z3. An existing CA in DIR is kept (adding a zone signs its identity
# with the same CA); identities and documents are made again. Keys are EC P-256, which
# Fast DDS 2.9's builtin.PKI-DH accepts; certificates last 10 years.
set -euf  # -f: no globbing, "*" is a partition name here

usage() { echo "usage: make-pki.sh DIR [zones...]" >&2; exit 2; }
[ $# -ge 1 ] || usage
DIR=$1; shift
[ $# -ge 1 ] || set -- z1 z2 z3
for z in "$@"; do
  # The zone id rule of core/util/zone_id.h, so that a partition name is always a zone id.
  case $z in
    ''|*[!A-Za-z0-9_.-]*) echo "make-pki.sh: zone id '$z' must be letters, digits, '_', '.' or '-'" >&2; exit 2 ;;
  esac
  [ ${#z} -le 64 ] || { echo "make-pki.sh: zone id '$z' is longer than 64 characters" >&2; exit 2; }
done
ZONES=$*
DAYS=${PLUGTHERM_PKI_DAYS:-3650}
ORG=plugtherm

mkdir -p "$DIR"
umask 077
CA_CERT=$DIR/ca.cert.pem
CA_KEY=$DIR/ca.key.pem

if [ ! -f "$CA_CERT" ] || [ ! -f "$CA_KEY" ]; then
  openssl ecparam -name prime256v1 -genkey -noout -out "$CA_KEY"
  openssl req -x509 -new -key "$CA_KEY" -sha256 -days "$DAYS" -subj "/O=$ORG/CN=plugtherm house CA" \
    -addext "basicConstraints=critical,CA:TRUE" -addext "keyUsage=critical,digitalSignature,keyCertSign,cRLSign" -out "$CA_CERT"
fi

# The period a permissions grant is valid: the same as the certificates'.
NOT_BEFORE=$(date -u -d "-1 day" +%Y-%m-%dT%H:%M:%S)  # a day early: clocks differ
NOT_AFTER=$(date -u -d "+$DAYS days" +%Y-%m-%dT%H:%M:%S)

smime_sign() {  # in.xml out.p7s: S/MIME clear-signed by the CA, as Access-Permissions reads it
  openssl smime -sign -text -in "$1" -out "$2" -signer "$CA_CERT" -inkey "$CA_KEY"
}

identity() {  # name: key and CA-signed certificate in DIR/name
  d=$DIR/$1
  mkdir -p "$d"
  openssl ecparam -name prime256v1 -genkey -noout -out "$d/key.pem"
  openssl req -new -key "$d/key.pem" -subj "/O=$ORG/CN=$1" -out "$d/cert.csr"
  printf 'basicConstraints=CA:FALSE\nkeyUsage=critical,digitalSignature,keyAgreement\n' > "$d/ext.cnf"
  openssl x509 -req -in "$d/cert.csr" -CA "$CA_CERT" -CAkey "$CA_KEY" -CAcreateserial -sha256 -days "$DAYS" \
    -extfile "$d/ext.cnf" -out "$d/cert.pem" 2>/dev/null
  rm -f "$d/cert.csr" "$d/ext.cnf"
}

subject() {  # the certificate's subject as Fast DDS compares it (RFC 2253)
  openssl x509 -in "$DIR/$1/cert.pem" -noout -subject -nameopt RFC2253 | sed 's/^subject=//'
}

topics_xml() {  # topic names (without the plugtherm/ prefix of core/dds/topics.h)
  for t in "$@"; do printf '            <topic>plugtherm/%s</topic>\n' "$t"; done
}
partitions_xml() {
  for p in "$@"; do printf '            <partition>%s</partition>\n' "$p"; done
}

ALL_TOPICS="zone_state setpoint transition train_request train_refusal model_update agent_status book_watermark"

# permissions NAME "published topics" "partitions": the grant of one identity. Every identity
# subscribes to every topic in every partition; a grant without published topics publishes nothing.
permissions() {
  name=$1 pub_topics=$2 pub_partitions=$3
  xml=$DIR/$name/permissions.xml
  {
    cat <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="$name">
      <subject_name>$(subject "$name")</subject_name>
      <validity>
        <not_before>$NOT_BEFORE</not_before>
        <not_after>$NOT_AFTER</not_after>
      </validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>232</max></id_range></domains>
EOF
    if [ -n "$pub_topics" ]; then
      echo "        <publish>"
      echo "          <topics>"; topics_xml $pub_topics; echo "          </topics>"
      echo "          <partitions>"; partitions_xml $pub_partitions; echo "          </partitions>"
      echo "        </publish>"
    fi
    cat <<EOF
        <subscribe>
          <topics>
$(topics_xml $ALL_TOPICS)
          </topics>
          <partitions>
            <partition>*</partition>
          </partitions>
        </subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
EOF
  } > "$xml"
  smime_sign "$xml" "$DIR/$name/permissions.p7s"
}

# Governance: no unauthenticated participant, discovery and liveliness encrypted, and every
# plugtherm topic's data and metadata encrypted (AES-GCM, which also authenticates: "signed").
cat > "$DIR/governance.xml" <<EOF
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
smime_sign "$DIR/governance.xml" "$DIR/governance.p7s"

EDGE_TOPICS="zone_state setpoint transition train_request agent_status"
for z in $ZONES; do
  identity "edge-$z"
  permissions "edge-$z" "$EDGE_TOPICS" "$z"
done
identity trainer
permissions trainer "model_update book_watermark train_refusal" "*"
identity dash
permissions dash "" ""
identity sim
permissions sim "zone_state" "$ZONES"
rm -f "$DIR/ca.cert.srl"
echo "make-pki.sh: CA, governance and identities edge-{$(echo $ZONES | tr ' ' ,)}, trainer, dash, sim in $DIR"
