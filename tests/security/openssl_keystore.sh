#!/bin/bash
# A keystore made the way SROS2 makes one, but with Debian's openssl command instead of
# rtgnav's code: the independent reference for "a keystore made by SROS2 works".
#   openssl_keystore.sh KEYSTORE DOMAIN_ID /enclave [/enclave ...]
# Same layout (public/, private/, enclaves/ with SROS2's relative symlinks), ECDSA P-256
# keys in PKCS#8, CN=<enclave> certificates from one CA, S/MIME (detached, text) signed
# governance and allow-everything permissions, as SROS2's `ros2 security create_enclave`.
set -euo pipefail
keystore=$1 domain=$2
shift 2
mkdir -p "$keystore"/{public,private,enclaves}
cd "$keystore"
openssl req -x509 -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -sha256 -days 3650 \
  -subj "/CN=sros2CA" -addext "basicConstraints=critical,CA:TRUE,pathlen:1" \
  -keyout private/ca.key.pem -out public/ca.cert.pem 2>/dev/null
for role in identity_ca permissions_ca; do
  ln -sf ca.cert.pem "public/$role.cert.pem"
  ln -sf ca.key.pem "private/$role.key.pem"
done
cat > enclaves/governance.xml <<GOV
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id>$domain</id></domains>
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
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
GOV
openssl smime -sign -text -in enclaves/governance.xml -out enclaves/governance.p7s \
  -signer public/permissions_ca.cert.pem -inkey private/permissions_ca.key.pem
for enclave in "$@"; do
  dir="enclaves${enclave}"
  mkdir -p "$dir"
  up=$(realpath --relative-to="$dir" .)
  ln -sf "$up/public/identity_ca.cert.pem" "$dir/identity_ca.cert.pem"
  ln -sf "$up/public/permissions_ca.cert.pem" "$dir/permissions_ca.cert.pem"
  ln -sf "$(realpath --relative-to="$dir" enclaves)/governance.p7s" "$dir/governance.p7s"
  openssl req -new -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -subj "/CN=${enclave//\//\\/}" \
    -keyout "$dir/key.pem" -out "$dir/req.csr" 2>/dev/null
  printf 'basicConstraints=CA:FALSE\n' > "$dir/ext.cnf"
  openssl x509 -req -in "$dir/req.csr" -CA public/identity_ca.cert.pem -CAkey private/identity_ca.key.pem \
    -CAcreateserial -days 3650 -sha256 -extfile "$dir/ext.cnf" -out "$dir/cert.pem" 2>/dev/null
  rm -f "$dir/req.csr" "$dir/ext.cnf"
  not_before=$(date -u -d "$(openssl x509 -in "$dir/cert.pem" -noout -startdate | cut -d= -f2)" +%Y-%m-%dT%H:%M:%S)
  not_after=$(date -u -d "$(openssl x509 -in "$dir/cert.pem" -noout -enddate | cut -d= -f2)" +%Y-%m-%dT%H:%M:%S)
  cat > "$dir/permissions.xml" <<PERM
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="$enclave">
      <subject_name>CN=$enclave</subject_name>
      <validity><not_before>$not_before</not_before><not_after>$not_after</not_after></validity>
      <allow_rule>
        <domains><id>$domain</id></domains>
        <publish><topics><topic>ros_discovery_info</topic><topic>rq/*</topic><topic>rr/*</topic><topic>rt/*</topic></topics></publish>
        <subscribe><topics><topic>ros_discovery_info</topic><topic>rq/*</topic><topic>rr/*</topic><topic>rt/*</topic></topics></subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
PERM
  openssl smime -sign -text -in "$dir/permissions.xml" -out "$dir/permissions.p7s" \
    -signer public/permissions_ca.cert.pem -inkey private/permissions_ca.key.pem
done
