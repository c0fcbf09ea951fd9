#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Makes the DDS Security folder of the pipeline with Debian's openssl: a CA (identity CA and
# permissions CA in one), the signed governance, and for each identity a key, a certificate and
# its signed permissions, which streak-security generates from the topic table. Only what is
# missing is made, so a second run adds identities and keeps the CA. Layout: see
# common/dds/include/streak/dds/security.hpp.
#   make-certs.sh [--tool streak-security] [--start YYYYMMDDHHMMSSZ --end YYYYMMDDHHMMSSZ]
#                 [--export ROOT] DIR [NAME[:ROLE] ...]
# NAME defaults to the seven roles (ingest graph buffer train predict echo robot); ROLE defaults
# to NAME, e.g. `make-certs.sh out/security kitchen-robot:robot`; a certificate's subject is
# O=STREAK, OU=ROLE, CN=NAME. --start/--end set the new certificates' validity (default: now,
# 10 years). --export ROOT also writes ROOT/NAME for each identity: a security folder of the same
# layout holding only the CA certificate, the governance and that one identity, without the CA's
# key or any other identity's, for a container that must hold its own key and no other.
set -euo pipefail
# streak-security: the one beside this script (build tree, image) or on PATH.
here=$(dirname "$0")
tool=${STREAK_SECURITY_TOOL:-streak-security}
[ -x "$here/streak-security" ] && [ -z "${STREAK_SECURITY_TOOL:-}" ] && tool=$here/streak-security
start=""
end=""
export_root=""
while [ $# -gt 0 ]; do
  case "$1" in
    --tool) tool=$2; shift 2 ;;
    --start) start=$2; shift 2 ;;
    --end) end=$2; shift 2 ;;
    --export) export_root=$2; shift 2 ;;
    -h|--help) sed -n '3,16p' "$0"; exit 0 ;;
    -*) echo "make-certs.sh: unknown option $1" >&2; exit 2 ;;
    *) break ;;
  esac
done
[ $# -ge 1 ] || { echo "make-certs.sh: no DIR (see --help)" >&2; exit 2; }
dir=$1; shift
identities=("$@")
[ ${#identities[@]} -gt 0 ] || identities=(ingest graph buffer train predict echo robot)
command -v openssl >/dev/null || { echo "make-certs.sh: openssl not found (apt-get install openssl)" >&2; exit 1; }
command -v "$tool" >/dev/null || { echo "make-certs.sh: $tool not found (build tools/security or pass --tool)" >&2; exit 1; }

ca=$dir/ca
mkdir -p "$ca/issued"
chmod 700 "$ca"
cnf=$ca/openssl.cnf
if [ ! -f "$cnf" ]; then
  cat > "$cnf" <<CNF
[ ca ]
default_ca = streak_ca
[ streak_ca ]
database = $ca/index.txt
serial = $ca/serial
new_certs_dir = $ca/issued
certificate = $ca/ca.pem
private_key = $ca/ca.key
default_md = sha256
default_days = 3650
policy = policy_any
unique_subject = no
x509_extensions = identity_ext
[ policy_any ]
organizationName = supplied
organizationalUnitName = supplied
commonName = supplied
[ identity_ext ]
basicConstraints = critical, CA:FALSE
keyUsage = critical, digitalSignature, keyAgreement
[ ca_ext ]
basicConstraints = critical, CA:TRUE
keyUsage = critical, keyCertSign, cRLSign, digitalSignature
subjectKeyIdentifier = hash
[ req ]
distinguished_name = req_dn
[ req_dn ]
CNF
  : > "$ca/index.txt"
  echo 1000 > "$ca/serial"
fi

new_key() { openssl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:P-256 -out "$1" 2>/dev/null; chmod 600 "$1"; }
# S/MIME signature by the permissions CA, the form Fast DDS's Access-Permissions plugin reads.
sign() { openssl smime -sign -text -in "$1" -out "$2" -signer "$ca/ca.pem" -inkey "$ca/ca.key"; }
# A certificate date as the XML dateTime of the permissions' validity.
xml_date() { date -u -d "$(openssl x509 -in "$1" -noout "$2" | cut -d= -f2)" +%Y-%m-%dT%H:%M:%S; }

if [ ! -f "$ca/ca.pem" ]; then
  new_key "$ca/ca.key"
  openssl req -config "$cnf" -x509 -new -sha256 -days 3650 -key "$ca/ca.key" \
    -subj "/O=STREAK/CN=STREAK CA" -extensions ca_ext -out "$ca/ca.pem"
  echo "make-certs: CA $ca/ca.pem"
fi
if [ ! -f "$dir/governance.p7s" ]; then
  "$tool" governance > "$dir/governance.xml"
  sign "$dir/governance.xml" "$dir/governance.p7s"
  echo "make-certs: governance $dir/governance.p7s"
fi

for entry in "${identities[@]}"; do
  name=${entry%%:*}
  role=${entry#*:}
  case "$name" in
    ""|ca|*/*|.*) echo "make-certs.sh: bad identity name '$name'" >&2; exit 2 ;;
  esac
  id=$dir/$name
  [ -f "$id/permissions.p7s" ] && continue
  mkdir -p "$id"
  new_key "$id/key.pem"
  openssl req -config "$cnf" -new -key "$id/key.pem" -subj "/O=STREAK/OU=$role/CN=$name" -out "$id/cert.csr"
  if ! signed=$(openssl ca -batch -config "$cnf" -notext -in "$id/cert.csr" -out "$id/cert.pem" \
    ${start:+-startdate "$start"} ${end:+-enddate "$end"} 2>&1); then
    echo "make-certs.sh: cannot sign $id/cert.pem: $signed" >&2
    exit 1
  fi
  rm "$id/cert.csr"
  subject=$(openssl x509 -in "$id/cert.pem" -noout -subject -nameopt RFC2253)
  if ! "$tool" permissions --identity "$name" --role "$role" --subject "${subject#subject=}" \
    --not-before "$(xml_date "$id/cert.pem" -startdate)" \
    --not-after "$(xml_date "$id/cert.pem" -enddate)" > "$id/permissions.xml"; then
    rm -r "$id"  # no half-made identity: the next run makes it whole
    exit 1
  fi
  sign "$id/permissions.xml" "$id/permissions.p7s"
  echo "make-certs: identity $name (role $role) in $id"
done

[ -n "$export_root" ] || exit 0
# export_file MODE FROM TO: copies only what differs, so a second run never replaces a file a
# running service may be reading.
export_file() { cmp -s "$2" "$3" || install -m "$1" "$2" "$3"; }
for entry in "${identities[@]}"; do
  name=${entry%%:*}
  out=$export_root/$name
  mkdir -p "$out/ca" "$out/$name"
  export_file 644 "$ca/ca.pem" "$out/ca/ca.pem"
  export_file 644 "$dir/governance.p7s" "$out/governance.p7s"
  export_file 644 "$dir/$name/cert.pem" "$out/$name/cert.pem"
  export_file 644 "$dir/$name/permissions.p7s" "$out/$name/permissions.p7s"
  export_file 600 "$dir/$name/key.pem" "$out/$name/key.pem"
  echo "make-certs: exported identity $name to $out"
done
