#!/bin/sh
# bad_identities.sh DIR OTHER: beside a house's PKI in DIR (deploy/security/make-pki.sh), the
# identities it must refuse:
#   DIR/expired    a dashboard certificate from our CA that expired in 2020
#   DIR/tampered   the dashboard's identity with its permissions edited after signing
#   DIR/foreign    the dashboard identity of another house (OTHER, its own CA)
set -eu
DIR=$1 OTHER=$2
HERE=$(cd "$(dirname "$0")" && pwd)
MAKE_PKI=$HERE/../../deploy/security/make-pki.sh
"$MAKE_PKI" "$OTHER" zA >/dev/null

# Expired: `openssl ca` is the openssl command that takes explicit start and end dates.
d=$DIR/expired
rm -rf "$d"; mkdir -p "$d/db"
: > "$d/db/index.txt"
echo 01 > "$d/db/serial"
cat > "$d/db/ca.cnf" <<CNF
[ca]
default_ca = house
[house]
database = $d/db/index.txt
new_certs_dir = $d/db
serial = $d/db/serial
default_md = sha256
policy = any
[any]
commonName = supplied
organizationName = optional
CNF
openssl ecparam -name prime256v1 -genkey -noout -out "$d/key.pem"
openssl req -new -key "$d/key.pem" -subj "/O=plugtherm/CN=expired" -out "$d/cert.csr"
openssl ca -batch -config "$d/db/ca.cnf" -cert "$DIR/ca.cert.pem" -keyfile "$DIR/ca-private/ca.key.pem" -notext \
  -startdate 20200101000000Z -enddate 20200201000000Z -in "$d/cert.csr" -out "$d/cert.pem" 2>/dev/null
sed -e 's/CN=dash,O=plugtherm/CN=expired,O=plugtherm/' -e 's/grant name="dash"/grant name="expired"/' \
  "$DIR/dash/permissions.xml" > "$d/permissions.xml"
openssl smime -sign -text -in "$d/permissions.xml" -out "$d/permissions.p7s" -signer "$DIR/ca.cert.pem" -inkey "$DIR/ca-private/ca.key.pem"
rm -rf "$d/db" "$d/cert.csr"

# Tampered: the signed text now lets the dashboard publish anything.
d=$DIR/tampered
rm -rf "$d"; cp -r "$DIR/dash" "$d"
sed -i 's|<default>DENY</default>|<default>ALLOW</default>|' "$d/permissions.p7s"
grep -q '<default>ALLOW</default>' "$d/permissions.p7s"

# Foreign: valid in its own house, signed by a CA ours does not know.
rm -rf "$DIR/foreign"; cp -r "$OTHER/dash" "$DIR/foreign"
