"""DDS Security keys and documents of a deployment (`imp_deploy keys`), made with Debian's openssl.

OUTDIR/ca/ holds the two CAs (identity and permissions; their private keys belong on the
operator's machine, never on the robot) and the unsigned documents; OUTDIR/<identity>/ holds
what one participant needs (transport/security.h): identity_ca.pem, cert.pem, key.pem,
permissions_ca.pem, governance.p7s, permissions.p7s and identity_crl.pem (the identity CA's
revocation list: both vendors' PKI-DH plugins refuse a participant whose certificate it lists;
`revoke` adds one). Identities: the deployment's components, the operator (imp_run), the
recorder, imp_bridge and imp_replay, named by idl/contract.yaml's `access:` table.
Keys are ECDSA P-256: with EC identities both vendors choose ECDH key agreement (docs/security.md).
"""

import datetime
import os
import shutil
import subprocess
import tempfile

import yaml

import contract

SUBJECT_ORG = "impedance_dds"
# Governance protection of each topic (docs/security.md, "per-topic protection"): the commands
# are always encrypted; the periodic streams are encrypted or, with `sign`, only signed.
ALWAYS_ENCRYPTED = ("imp/joint_command", "imp/mode_command")
PROTECTIONS = ("encrypt", "sign")


class KeysError(Exception):
    """A failed openssl step or a bad argument, with what was being made."""


def access_table():
    """{identity: (publish, subscribe)} of contract.yaml's `access:`, `all` added to each component."""
    with open(contract.PATH, encoding="utf-8") as f:
        access = yaml.safe_load(f)["access"]
    common = access.pop("all")
    table = {}
    for identity, rules in access.items():
        publish, subscribe = list(rules["publish"]), list(rules["subscribe"])
        if identity in contract.COMPONENTS:
            publish += common["publish"]
            subscribe += common["subscribe"]
        table[identity] = (publish, subscribe)
    return table


def subject(identity):
    """The identity's X.509 subject as the permissions document names it."""
    return f"CN={identity},O={SUBJECT_ORG}"


def openssl(*args, what):
    proc = subprocess.run(["openssl", *args], capture_output=True, text=True)
    if proc.returncode != 0:
        raise KeysError(f"openssl failed making {what}: {proc.stderr.strip()}")


def utc(text):
    """'YYYY-MM-DD' or 'YYYY-MM-DDTHH:MM:SS' (UTC) -> datetime."""
    try:
        return datetime.datetime.fromisoformat(text).replace(tzinfo=datetime.timezone.utc)
    except ValueError as e:
        raise KeysError(f"not a date: '{text}' (expected YYYY-MM-DD[THH:MM:SS])") from e


def make_ca(folder, name, generation):
    """A self-signed EC CA (10 years): FOLDER/NAME.pem and FOLDER/NAME.key. Its subject names the
    key set's `generation`, so that two sets' CAs are told apart (rotation, error messages)."""
    key, cert = os.path.join(folder, name + ".key"), os.path.join(folder, name + ".pem")
    openssl("ecparam", "-name", "prime256v1", "-genkey", "-noout", "-out", key, what=key)
    openssl("req", "-new", "-x509", "-key", key, "-out", cert, "-days", "3650", "-sha256",
            "-subj", f"/O={SUBJECT_ORG}/CN={name} {generation}",
            "-addext", "basicConstraints=critical,CA:TRUE",
            what=cert)
    return cert, key


CA_CONFIG = """[ca]
default_ca = imp
[imp]
database = {dir}/index.txt
new_certs_dir = {dir}
serial = {dir}/serial
default_md = sha256
policy = any
unique_subject = no
[any]
organizationName = supplied
commonName = supplied
"""


def make_identity(ca_dir, ca_cert, ca_key, identity, folder, not_before, not_after):
    """key.pem and cert.pem of one identity, signed by the identity CA, valid in the period."""
    key, cert = os.path.join(folder, "key.pem"), os.path.join(folder, "cert.pem")
    with tempfile.TemporaryDirectory(dir=ca_dir) as work:
        csr = os.path.join(work, "csr.pem")
        with open(os.path.join(work, "index.txt"), "w", encoding="utf-8"):
            pass
        with open(os.path.join(work, "serial"), "w", encoding="utf-8") as f:
            f.write(os.urandom(8).hex() + "\n")
        config = os.path.join(work, "ca.cnf")
        with open(config, "w", encoding="utf-8") as f:
            f.write(CA_CONFIG.format(dir=work))
        openssl("ecparam", "-name", "prime256v1", "-genkey", "-noout", "-out", key, what=key)
        os.chmod(key, 0o600)
        openssl("req", "-new", "-key", key, "-out", csr, "-subj",
                f"/O={SUBJECT_ORG}/CN={identity}", what=csr)
        stamp = "%Y%m%d%H%M%SZ"
        openssl("ca", "-batch", "-notext", "-config", config, "-cert", ca_cert, "-keyfile", ca_key,
                "-in", csr, "-out", cert, "-startdate", not_before.strftime(stamp),
                "-enddate", not_after.strftime(stamp), what=cert)


CRL_CONFIG = """[ca]
default_ca = imp
[imp]
database = {dir}/index.txt
crlnumber = {dir}/crlnumber
default_md = sha256
default_crl_days = {days}
"""


def crl_config(ca_dir):
    """The identity CA's revocation database under ca/crl/ (made on first use): its config file."""
    folder = os.path.join(ca_dir, "crl")
    config = os.path.join(folder, "ca.cnf")
    if not os.path.exists(config):
        os.makedirs(folder, exist_ok=True)
        with open(os.path.join(folder, "index.txt"), "w", encoding="utf-8"):
            pass
        with open(os.path.join(folder, "crlnumber"), "w", encoding="utf-8") as f:
            f.write("01\n")
        with open(os.path.join(ca_dir, "crl_days"), encoding="utf-8") as f:
            days = int(f.read())
        with open(config, "w", encoding="utf-8") as f:
            f.write(CRL_CONFIG.format(dir=folder, days=days))
    return config


def write_crl(outdir):
    """Signs the identity CA's revocation list (ca/identity_crl.pem) and copies it into every
    identity folder of `outdir` as identity_crl.pem; returns those identities."""
    ca_dir = os.path.join(outdir, "ca")
    crl = os.path.join(ca_dir, "identity_crl.pem")
    openssl("ca", "-gencrl", "-config", crl_config(ca_dir), "-cert",
            os.path.join(ca_dir, "identity_ca.pem"), "-keyfile",
            os.path.join(ca_dir, "identity_ca.key"), "-out", crl, what=crl)
    folders = sorted(n for n in os.listdir(outdir)
                     if os.path.exists(os.path.join(outdir, n, "cert.pem")))
    for name in folders:
        shutil.copy(crl, os.path.join(outdir, name, "identity_crl.pem"))
    return folders


def revoke(outdir, identities):
    """Revokes the certificates of `identities` in the key set `outdir` (made by make(): its ca/
    with the CA's private key is needed) and rewrites every folder's identity_crl.pem. The
    revoked folders stay (a process started with one is refused); copy the new identity_crl.pem
    to every host. Returns the identities whose folders got the new list."""
    ca_dir = os.path.join(outdir, "ca")
    if not os.path.exists(os.path.join(ca_dir, "identity_ca.key")):
        raise KeysError(f"{ca_dir}: no identity CA private key (not a key set of imp_deploy keys, "
                        "or its ca/ was moved off this machine)")
    for identity in identities:
        cert = os.path.join(outdir, identity, "cert.pem")
        if not os.path.exists(cert):
            raise KeysError(f"no identity '{identity}' in {outdir} (no {cert})")
        openssl("ca", "-config", crl_config(ca_dir), "-cert",
                os.path.join(ca_dir, "identity_ca.pem"), "-keyfile",
                os.path.join(ca_dir, "identity_ca.key"), "-revoke", cert,
                "-crl_reason", "keyCompromise", what=f"the revocation of {cert}")
    return write_crl(outdir)


def governance_xml(protection):
    """The domain's rules: authenticated participants only, join access control, discovery and
    liveliness encrypted, each topic signed or encrypted (ALWAYS_ENCRYPTED, `protection`)."""
    periodic = "ENCRYPT" if protection == "encrypt" else "SIGN"

    def rule(expression, kind):
        return (f"        <topic_rule><topic_expression>{expression}</topic_expression>"
                "<enable_discovery_protection>true</enable_discovery_protection>"
                "<enable_liveliness_protection>true</enable_liveliness_protection>"
                "<enable_read_access_control>true</enable_read_access_control>"
                "<enable_write_access_control>true</enable_write_access_control>"
                f"<metadata_protection_kind>{kind}</metadata_protection_kind>"
                f"<data_protection_kind>{kind}</data_protection_kind></topic_rule>\n")

    rules = "".join(rule(t, "ENCRYPT") for t in ALWAYS_ENCRYPTED) + rule("*", periodic)
    return f"""<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>0</min><max>230</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
{rules}      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
"""


def permissions_xml(identity, publish, subscribe, not_before, not_after):
    """One grant: the identity may publish and subscribe exactly these topics; default DENY."""
    stamp = "%Y-%m-%dT%H:%M:%S"

    def topics(names):
        return "".join(f"<topic>{n}</topic>" for n in names)

    rules = ""
    if publish:
        rules += ("        <allow_rule><domains><id_range><min>0</min><max>230</max></id_range>"
                  f"</domains><publish><topics>{topics(publish)}</topics></publish></allow_rule>\n")
    if subscribe:
        rules += ("        <allow_rule><domains><id_range><min>0</min><max>230</max></id_range>"
                  f"</domains><subscribe><topics>{topics(subscribe)}</topics></subscribe>"
                  "</allow_rule>\n")
    return f"""<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="{identity}">
      <subject_name>{subject(identity)}</subject_name>
      <validity><not_before>{not_before.strftime(stamp)}</not_before><not_after>{not_after.strftime(stamp)}</not_after></validity>
{rules}      <default>DENY</default>
    </grant>
  </permissions>
</dds>
"""


def sign(text, path, ca_cert, ca_key):
    """Writes `text` to PATH without its .p7s and its S/MIME signature (by the CA) to PATH."""
    plain = path[:-len(".p7s")] + ".xml"
    with open(plain, "w", encoding="utf-8") as f:
        f.write(text)
    openssl("smime", "-sign", "-text", "-in", plain, "-out", path, "-signer", ca_cert,
            "-inkey", ca_key, what=path)


def make(identities, outdir, protection="encrypt", not_before=None, not_after=None, days=365):
    """Creates the CAs, one folder per identity and the governance; returns the identities.
    `not_before`/`not_after` (datetimes) default to now and now + `days`."""
    if protection not in PROTECTIONS:
        raise KeysError(f"protection '{protection}': expected one of {', '.join(PROTECTIONS)}")
    if shutil.which("openssl") is None:
        raise KeysError("openssl not found (tools/install_deps.sh installs it)")
    now = datetime.datetime.now(datetime.timezone.utc).replace(microsecond=0)
    not_before = not_before or now
    not_after = not_after or not_before + datetime.timedelta(days=days)
    if not_after <= not_before:
        raise KeysError(f"validity ends ({not_after}) before it begins ({not_before})")
    table = access_table()
    unknown = [i for i in identities if i not in table]
    if unknown:
        raise KeysError(f"no access rules in {contract.PATH} for: {', '.join(unknown)}")
    ca_dir = os.path.join(outdir, "ca")
    os.makedirs(ca_dir, exist_ok=True)
    os.chmod(ca_dir, 0o700)
    shutil.rmtree(os.path.join(ca_dir, "crl"), ignore_errors=True)  # a former set's revocations
    generation = now.strftime("%Y%m%dT%H%M%SZ") + "-" + os.urandom(4).hex()
    id_cert, id_key = make_ca(ca_dir, "identity_ca", generation)
    perm_cert, perm_key = make_ca(ca_dir, "permissions_ca", generation)
    with open(os.path.join(ca_dir, "crl_days"), "w", encoding="utf-8") as f:
        # The revocation list is valid as long as the identities (a stale list refuses everyone).
        f.write(str(max(1, (not_after - now).days + 1)) + "\n")
    governance = os.path.join(ca_dir, "governance.p7s")
    sign(governance_xml(protection), governance, perm_cert, perm_key)
    for identity in identities:
        folder = os.path.join(outdir, identity)
        os.makedirs(folder, exist_ok=True)
        make_identity(ca_dir, id_cert, id_key, identity, folder, not_before, not_after)
        shutil.copy(id_cert, os.path.join(folder, "identity_ca.pem"))
        shutil.copy(perm_cert, os.path.join(folder, "permissions_ca.pem"))
        shutil.copy(governance, os.path.join(folder, "governance.p7s"))
        publish, subscribe = table[identity]
        sign(permissions_xml(identity, publish, subscribe, not_before, not_after),
             os.path.join(folder, "permissions.p7s"), perm_cert, perm_key)
    write_crl(outdir)
    return identities
