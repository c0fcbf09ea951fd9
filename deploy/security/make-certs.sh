#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Makes the DDS Security folder of the pipeline with Debian's openssl: a CA (identity CA and
# permissions CA in one) and its revocation list, the signed governance, and for each identity a
# key, a certificate and its signed permissions, which streak-security generates from the topic
# table. A second run adds identities and keeps the CA, the keys and the certificates; it
# regenerates and re-signs the governance, and the permissions of every identity of DIR issued by
# the CA, whenever streak-security now writes them differently from the stored .xml (a topic added
# to the table), and says which. Everything is written under umask 077 (every key and the CA folder
# are the owner's only). Layout: see common/dds/include/streak/dds/security.hpp.
#   make-certs.sh [--tool streak-security] [--days N] [--start YYYYMMDDHHMMSSZ --end YYYYMMDDHHMMSSZ]
#                 [--crl-days N] [--rtps-protection SIGN|NONE] [--naming plain|ros2]
#                 [--export ROOT] DIR
#                 [NAME[:ROLE[:HOUSEHOLD,...]] ...]
#   make-certs.sh [--crl-days N] --revoke NAME DIR
# NAME defaults to the seven roles (ingest graph buffer train predict echo robot); ROLE defaults
# to NAME, e.g. `make-certs.sh out/security kitchen-robot:robot`; a certificate's subject is
# O=STREAK, OU=ROLE, CN=NAME, and an L=HOUSEHOLD for each household given: the services then take
# from it only samples of those households (`kitchen-robot:robot:household3` reports household3
# and no other). New identity certificates are valid from now for --days N (default
# 90 days); --start/--end set their validity instead. The CA's own certificate lasts 3650 days.
# DIR/ca/crl.pem, the CA's revocation list, always exists (empty at first; every service loads
# it) and is valid for --crl-days N (default 365): a run rewrites it when a certificate was
# revoked since or once half of that has passed. A participant that outlives it refuses every new
# peer, so run make-certs.sh at least every half year.
# --revoke NAME (repeatable) revokes DIR/NAME/cert.pem (openssl ca -revoke) and rewrites
# DIR/ca/crl.pem; nothing else is made. Copy crl.pem to every host (a run with --export updates
# the exports) and restart the services: a participant reads it when it starts.
# --rtps-protection: NONE (default) or SIGN, which signs every RTPS message between authenticated
# participants; Debian's Fast DDS 2.9.1 then aborts (an assertion in add_statistics_submessage)
# when participants join and leave beside a secured pair (README). Give SIGN on every run: a run
# without it regenerates the NONE governance.
# --naming: the topic names the permissions grant, plain (default, or STREAK_NAMING when set) or
# ros2 (rt/streak/..., the services' --naming ros2). Give the services' naming on every run: a run
# with the other one re-signs every identity's permissions for it.
# --export ROOT also writes ROOT/NAME for each identity: a security folder of the same layout
# holding only the CA certificate, its revocation list, the governance and that one identity,
# without the CA's key or any other identity's, for a container that must hold its own key and
# no other.
set -euo pipefail
umask 077  # keys, the CA folder and everything else the owner's only; --export sets its own modes
# streak-security: the one beside this script (build tree, image) or on PATH.
here=$(dirname "$0")
tool=${STREAK_SECURITY_TOOL:-streak-security}
[ -x "$here/streak-security" ] && [ -z "${STREAK_SECURITY_TOOL:-}" ] && tool=$here/streak-security
start=""
end=""
days=90
crl_days=365
rtps_protection=NONE
naming=${STREAK_NAMING:-plain}
export_root=""
revoke=()
die() { echo "make-certs.sh: $*" >&2; exit 1; }
usage() { echo "make-certs.sh: $*" >&2; exit 2; }
while [ $# -gt 0 ]; do
  case "$1" in
    -h|--help) sed -n '3,/^set -euo/{/^#/s/^# \{0,1\}//p}' "$0"; exit 0 ;;
    --tool|--start|--end|--days|--crl-days|--rtps-protection|--naming|--export|--revoke)
      [ $# -ge 2 ] || usage "$1 needs a value (see --help)" ;;&
    --tool) tool=$2; shift 2 ;;
    --start) start=$2; shift 2 ;;
    --end) end=$2; shift 2 ;;
    --days) days=$2; shift 2 ;;
    --crl-days) crl_days=$2; shift 2 ;;
    --rtps-protection) rtps_protection=$2; shift 2 ;;
    --naming) naming=$2; shift 2 ;;
    --export) export_root=$2; shift 2 ;;
    --revoke) revoke+=("$2"); shift 2 ;;
    -*) usage "unknown option $1" ;;
    *) break ;;
  esac
done
[ $# -ge 1 ] || usage "no DIR (see --help)"
dir=$1; shift
identities=("$@")
[ ${#identities[@]} -gt 0 ] || identities=(ingest graph buffer train predict echo robot)
for option in "--days $days" "--crl-days $crl_days"; do
  [[ ${option#* } =~ ^[1-9][0-9]{0,4}$ ]] || usage "${option% *} '${option#* }' is not a number of days"
done
case "$rtps_protection" in
  SIGN|NONE) ;;
  *) usage "--rtps-protection is SIGN or NONE, not '$rtps_protection'" ;;
esac
case "$naming" in
  plain|ros2) ;;
  *) usage "--naming is plain or ros2, not '$naming'" ;;
esac
command -v openssl >/dev/null || die "openssl not found (apt-get install openssl)"
if [ ${#revoke[@]} -eq 0 ]; then
  command -v "$tool" >/dev/null || die "$tool not found (build tools/security or pass --tool)"
fi

ca=$dir/ca
cnf=$ca/openssl.cnf
check_name() {
  case "$1" in
    ""|ca|*/*|.*) usage "bad identity name '$1'" ;;
  esac
}
# Issued by this CA, whatever the dates: what this script may revoke and re-sign permissions for.
issued_here() { openssl verify -no_check_time -CAfile "$ca/ca.pem" "$1" >/dev/null 2>&1; }
# The role in a certificate: its subject's OU.
cert_role() {
  openssl x509 -in "$1" -noout -subject -nameopt RFC2253 | sed 's/^subject=//' | tr ',' '\n' |
    sed -n 's/^OU=//p' | head -n 1
}
revoked_in_index() { awk -F'\t' '$1 == "R"' "$ca/index.txt" | wc -l; }
revoked_in_crl() { openssl crl -in "$ca/crl.pem" -noout -text | grep -c 'Serial Number:' || true; }
write_crl() {
  local out
  out=$(openssl ca -config "$cnf" -gencrl -crldays "$crl_days" -out "$ca/crl.pem.new" 2>&1) ||
    die "cannot write $ca/crl.pem: $out"
  mv "$ca/crl.pem.new" "$ca/crl.pem"
  echo "make-certs: revocation list $ca/crl.pem ($(revoked_in_index) revoked, valid until" \
    "$(openssl crl -in "$ca/crl.pem" -noout -nextupdate | cut -d= -f2))"
}
# Missing, unreadable, behind the CA's database (a certificate revoked since, e.g. by hand with
# openssl ca -revoke), or past half of its lifetime.
crl_stale() {
  openssl crl -in "$ca/crl.pem" -noout 2>/dev/null || return 0
  [ "$(revoked_in_crl)" -eq "$(revoked_in_index)" ] || return 0
  local next
  next=$(date -u -d "$(openssl crl -in "$ca/crl.pem" -noout -nextupdate | cut -d= -f2)" +%s) ||
    return 0
  [ "$next" -lt $(($(date +%s) + crl_days * 86400 / 2)) ]
}
revoke_identity() {
  local name=$1 cert=$dir/$1/cert.pem serial out
  check_name "$name"
  [ -f "$cert" ] || die "$cert: missing (nothing to revoke)"
  issued_here "$cert" || die "$cert: not issued by the CA $ca/ca.pem, so not revocable by it"
  serial=$(openssl x509 -in "$cert" -noout -serial)
  serial=${serial#serial=}
  if awk -F'\t' -v s="$serial" '$1 == "R" && $4 == s {r = 1} END {exit !r}' "$ca/index.txt"; then
    echo "make-certs: $cert (serial $serial) was revoked already"
    return
  fi
  out=$(openssl ca -config "$cnf" -revoke "$cert" 2>&1) || die "cannot revoke $cert: $out"
  echo "make-certs: revoked $name: $cert (serial $serial)"
}

if [ ${#revoke[@]} -gt 0 ]; then
  [ -z "$export_root" ] && [ $# -eq 0 ] || usage "--revoke makes nothing else: run without it to add or export"
  [ -f "$ca/ca.key" ] || die "$ca/ca.key: missing (revoke on the machine that keeps the CA)"
  for name in "${revoke[@]}"; do revoke_identity "$name"; done
  write_crl
  echo "make-certs: copy $ca/crl.pem to every host (make-certs.sh --export ROOT $dir updates the" \
    "exports) and restart the services; to issue an identity anew, remove its folder and run" \
    "make-certs.sh $dir NAME:ROLE"
  exit 0
fi

mkdir -p "$ca/issued"
chmod 700 "$ca"  # also a CA folder made before the umask
# Written on every run: a folder made by an older version gets this one's policy (L=HOUSEHOLD).
cat > "$cnf" <<CNF
[ ca ]
default_ca = streak_ca
[ streak_ca ]
database = $ca/index.txt
serial = $ca/serial
crlnumber = $ca/crlnumber
new_certs_dir = $ca/issued
certificate = $ca/ca.pem
private_key = $ca/ca.key
default_md = sha256
default_days = 90
default_crl_days = 365
policy = policy_any
unique_subject = no
x509_extensions = identity_ext
[ policy_any ]
organizationName = supplied
organizationalUnitName = supplied
localityName = optional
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
if [ ! -f "$ca/index.txt" ]; then
  : > "$ca/index.txt"
  echo 1000 > "$ca/serial"
  echo 1000 > "$ca/crlnumber"
fi

new_key() { openssl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:P-256 -out "$1" 2>/dev/null; chmod 600 "$1"; }
# S/MIME signature by the permissions CA, the form Fast DDS's Access-Permissions plugin reads.
sign() { openssl smime -sign -text -in "$1" -out "$2" -signer "$ca/ca.pem" -inkey "$ca/ca.key"; }
# A certificate date as the XML dateTime of the permissions' validity.
xml_date() { date -u -d "$(openssl x509 -in "$1" -noout "$2" | cut -d= -f2)" +%Y-%m-%dT%H:%M:%S; }
# install_signed XML: XML.new (just generated) becomes XML, signed into the .p7s beside it, unless
# XML says the same already and the .p7s exists. 0 when it wrote them. The .p7s goes first, so an
# interrupted run leaves an XML that differs and the next run signs again.
install_signed() {
  local p7s=${1%.xml}.p7s
  if [ -f "$p7s" ] && cmp -s "$1.new" "$1"; then
    rm "$1.new"
    return 1
  fi
  sign "$1.new" "$p7s.new"
  mv "$p7s.new" "$p7s"
  mv "$1.new" "$1"
}
# permissions_new NAME ROLE: DIR/NAME/permissions.xml.new for DIR/NAME/cert.pem, from the table.
permissions_new() {
  local id=$dir/$1 subject
  subject=$(openssl x509 -in "$id/cert.pem" -noout -subject -nameopt RFC2253)
  if ! "$tool" permissions --identity "$1" --role "$2" --subject "${subject#subject=}" \
    --naming "$naming" --not-before "$(xml_date "$id/cert.pem" -startdate)" \
    --not-after "$(xml_date "$id/cert.pem" -enddate)" > "$id/permissions.xml.new"; then
    rm -f "$id/permissions.xml.new"
    return 1
  fi
}

if [ ! -f "$ca/ca.pem" ]; then
  new_key "$ca/ca.key"
  openssl req -config "$cnf" -x509 -new -sha256 -days 3650 -key "$ca/ca.key" \
    -subj "/O=STREAK/CN=STREAK CA" -extensions ca_ext -out "$ca/ca.pem"
  echo "make-certs: CA $ca/ca.pem (3650 days)"
  write_crl  # empty, so that every service can load it from the start
fi
had_governance=$([ -f "$dir/governance.p7s" ] && echo yes || echo no)
if ! "$tool" governance --rtps-protection "$rtps_protection" > "$dir/governance.xml.new"; then
  rm -f "$dir/governance.xml.new"
  die "$tool governance failed"
fi
if install_signed "$dir/governance.xml"; then
  if [ "$had_governance" = yes ]; then
    echo "make-certs: regenerated the governance $dir/governance.p7s (streak-security writes" \
      "another now, rtps_protection_kind $rtps_protection)"
  else
    echo "make-certs: governance $dir/governance.p7s"
  fi
fi

declare -A made=()
for entry in "${identities[@]}"; do
  name=${entry%%:*}
  rest=${entry#*:}
  role=${rest%%:*}
  households=""
  [[ $rest == *:* ]] && households=${rest#*:}
  check_name "$name"
  # L=HOUSEHOLD for each household the identity is limited to (the readers drop its other ones).
  places=""
  if [ -n "$households" ]; then
    IFS=, read -r -a list <<< "$households"
    for household in "${list[@]}"; do
      [[ $household =~ ^[A-Za-z0-9_.-]+$ ]] || usage "bad household name '$household' in $entry"
      places+="/L=$household"
    done
  fi
  id=$dir/$name
  if [ -f "$id/permissions.p7s" ]; then
    # An identity's role is its certificate's: changing it takes a new certificate.
    if [[ $entry == *:* ]] && [ -f "$id/cert.pem" ] && [ "$(cert_role "$id/cert.pem")" != "$role" ]; then
      die "$id/cert.pem has role $(cert_role "$id/cert.pem"), not $role: to change it," \
        "make-certs.sh --revoke $name $dir, remove $id and run again"
    fi
    continue
  fi
  mkdir -p "$id"
  new_key "$id/key.pem"
  openssl req -config "$cnf" -new -key "$id/key.pem" -subj "/O=STREAK/OU=$role$places/CN=$name" -out "$id/cert.csr"
  if ! signed=$(openssl ca -batch -config "$cnf" -notext -in "$id/cert.csr" -out "$id/cert.pem" \
    -days "$days" ${start:+-startdate "$start"} ${end:+-enddate "$end"} 2>&1); then
    echo "make-certs.sh: cannot sign $id/cert.pem: $signed" >&2
    exit 1
  fi
  rm "$id/cert.csr"
  if ! permissions_new "$name" "$role"; then
    rm -r "$id"  # no half-made identity: the next run makes it whole
    exit 1
  fi
  mv "$id/permissions.xml.new" "$id/permissions.xml"
  sign "$id/permissions.xml" "$id/permissions.p7s"
  made[$name]=1
  echo "make-certs: identity $name (role $role) in $id, valid until" \
    "$(openssl x509 -in "$id/cert.pem" -noout -enddate | cut -d= -f2)"
done

# Every other identity of DIR: its permissions again from the table, with the role and validity of
# its certificate; written and re-signed only when they differ from its permissions.xml. A
# certificate of another CA is not this CA's to grant anything to.
for id in "$dir"/*/; do
  id=${id%/}
  name=${id##*/}
  [ "$name" != ca ] && [ -z "${made[$name]:-}" ] || continue
  [ -f "$id/cert.pem" ] && [ -f "$id/permissions.p7s" ] && issued_here "$id/cert.pem" || continue
  role=$(cert_role "$id/cert.pem")
  permissions_new "$name" "$role" || die "cannot regenerate the permissions of $id (role '$role')"
  if install_signed "$id/permissions.xml"; then
    echo "make-certs: regenerated the permissions of $name (role $role): $id/permissions.p7s"
  fi
done

crl_stale && write_crl

[ -n "$export_root" ] || exit 0
# export_file MODE FROM TO: copies only what differs, so a second run never replaces a file a
# running service may be reading.
export_file() { cmp -s "$2" "$3" || install -m "$1" "$2" "$3"; }
for entry in "${identities[@]}"; do
  name=${entry%%:*}
  out=$export_root/$name
  mkdir -p "$out/ca" "$out/$name"
  export_file 644 "$ca/ca.pem" "$out/ca/ca.pem"
  export_file 644 "$ca/crl.pem" "$out/ca/crl.pem"
  export_file 644 "$dir/governance.p7s" "$out/governance.p7s"
  export_file 644 "$dir/$name/cert.pem" "$out/$name/cert.pem"
  export_file 644 "$dir/$name/permissions.p7s" "$out/$name/permissions.p7s"
  export_file 600 "$dir/$name/key.pem" "$out/$name/key.pem"
  echo "make-certs: exported identity $name to $out"
done
