"""The deployment file's schema, as data, and the small validator that checks a document against it.

A JSON-Schema-like subset: `type` (object, string, integer, number, boolean, null or a list of
them), `properties`, `required`, `additionalProperties` (a schema; absent: unknown keys are
refused), `propertyNames`, `minProperties`, `enum`, `minimum`, `maximum`, `exclusiveMinimum`,
`minLength`, `pattern` (with `pattern_text`, what it means in words) and `default`; `{}`
accepts anything, and only an `object` node looks into a mapping's keys. Component
names, vendors and QoS keys come from idl/contract.yaml. What needs more than one key or a file
(hosts used but not defined, addresses, files that exist) is checked by deployment.py.
"""

import re

from contract import COMPONENTS, QOS_KEYS, VENDORS

CLOCKS = ("lockstep", "wall")  # imp_run --clock; also the top-level keys of the QoS file
DISCOVERY = ("unicast", "multicast", "server")
SERVER_PORT = 11811  # `fastdds discovery`'s default UDP port

_STRING = {"type": "string", "minLength": 1}
# force_sensor's F/T devices (force_sensor/process_config.h): the plant's sensor model, or the
# ATI Net F/T driver, whose box imp_deploy then starts too (imp_netft_emulator, same host).
FT_DEVICES = ("sim", "netft")
# joint_io's devices (joint_io/process_config.h): the simulated plant's, or the udp_image plug-in,
# whose I/O box imp_deploy then starts too (imp_udp_image_emulator, same host).
JOINT_DEVICES = ("plant", "udp_image")
_ENV = {"type": ["object", "null"], "default": None,
        "propertyNames": {"pattern": r"[A-Za-z_][A-Za-z0-9_]*",
                          "pattern_text": "an environment variable name"},
        "additionalProperties": {"type": ["string", "integer", "number"]}}
_NUMBER_GE_0 = {"type": "number", "minimum": 0}

HOST = {
    "type": "object",
    "required": ["reach"],
    "properties": {
        "reach": _STRING,        # local | netns NAME | ssh USER@HOST (deployment.py parses it)
        "address": _STRING,      # IPv4
        "env": _ENV,
        "vendor": {"enum": list(VENDORS)},  # default of the components on this host
        "ssh_config": _STRING,   # file, for 'reach: ssh' hosts
        "prefix": _STRING,       # installed prefix there (PREFIX/bin, PREFIX/share/impedance_dds)
    },
}

COMPONENT = {
    "type": "object",
    "required": ["host"],
    "properties": {
        "host": _STRING,
        "vendor": {"enum": list(VENDORS)},
        "config": _STRING,
        "env": _ENV,
        "domain": {"type": "integer"},  # must be the deployment's
        # force_sensor: FT_DEVICES; joint_io: JOINT_DEVICES (deployment.py); no other component
        "device": {"enum": list(FT_DEVICES) + list(JOINT_DEVICES)},
    },
}

DEPLOYMENT = {
    "type": "object",
    "required": ["name", "hosts", "components", "config"],
    "properties": {
        "name": {"type": "string", "pattern": r"[A-Za-z0-9_-]+",
                 "pattern_text": "letters, digits, '_' or '-'"},
        "description": {},
        "domain": {"type": "integer", "minimum": 0, "maximum": 230, "default": 0},
        "clock": {"enum": list(CLOCKS), "default": "lockstep"},
        "discovery": {"enum": list(DISCOVERY), "default": "unicast"},
        "discovery_server": {
            "type": ["object", "null"], "default": None,
            "properties": {"host": _STRING,
                           "port": {"type": "integer", "minimum": 1024, "maximum": 65535,
                                    "default": SERVER_PORT}}},
        "config": _STRING,
        "qos": _STRING,
        "qos_override": {"type": ["object", "null"], "default": None,
                         "additionalProperties": {}},  # keys: qos_override(QoS file), below
        "vendor": {"enum": list(VENDORS), "default": "fastdds"},
        # DDS Security (docs/security.md); YAML reads on/off as booleans. Default: on with
        # more than one host.
        "security": {"type": ["boolean", "null"], "default": None},
        "keys": {"type": ["string", "null"], "minLength": 1, "default": None},
        "profile": {"type": ["string", "null"], "minLength": 1, "default": None},
        "launcher": _STRING,
        "env": _ENV,
        "hosts": {"type": "object", "minProperties": 1, "additionalProperties": HOST},
        "components": {"type": "object", "required": list(COMPONENTS),
                       "properties": {c: COMPONENT for c in COMPONENTS}},
        "link": {"type": ["object", "null"], "default": None,
                 "properties": {"delay_ms": dict(_NUMBER_GE_0, default=0.0),
                                "jitter_ms": dict(_NUMBER_GE_0, default=0.0),
                                "loss": {"type": "number", "minimum": 0, "maximum": 1,
                                         "default": 0.0}}},
    },
}

# The value of each key of one QoS stream class (docs/qos.md, runtime/qos_profile.cc).
QOS_VALUE = {
    "reliable": {"type": "boolean"},
    "transient_local": {"type": "boolean"},
    "history": {"type": "integer", "minimum": 0},
    "deadline_periods": {"type": "number", "exclusiveMinimum": 0},
    "deadline_s": {"type": "number", "exclusiveMinimum": 0},
    "lease_periods": {"type": "number", "exclusiveMinimum": 0},
    "lease_s": {"type": "number", "exclusiveMinimum": 0},
    "liveliness": {"enum": ["automatic", "manual_by_topic"]},
}
if set(QOS_VALUE) != set(QOS_KEYS):
    raise ImportError(f"deploy/schema.py: QOS_VALUE covers {sorted(QOS_VALUE)}, "
                      f"idl/contract.yaml's qos_keys are {sorted(QOS_KEYS)}")


def qos_override(qos_file):
    """Schema of `qos_override:` for the QoS file `qos_file` (its contents): the file's clocks
    and stream classes, each with the keys of the contract."""
    stream = {"type": "object", "properties": {k: QOS_VALUE[k] for k in QOS_KEYS}}
    return {"type": "object", "properties": {
        clock: {"type": "object", "properties": {s: stream for s in streams}}
        for clock, streams in qos_file.items() if isinstance(streams, dict)}}


class SchemaError(Exception):
    """A value that breaks the schema: `key` is its path (a.b.c), `reason` the rule it breaks."""

    def __init__(self, key, reason):
        super().__init__(f"{key}: {reason}")
        self.key = key
        self.reason = reason


def _join(path, key):
    return f"{path}.{key}" if path else str(key)


_TYPES = {
    "object": (lambda v: isinstance(v, dict), "a mapping"),
    "string": (lambda v: isinstance(v, str), "a string"),
    "integer": (lambda v: isinstance(v, int) and not isinstance(v, bool), "an integer"),
    "number": (lambda v: isinstance(v, (int, float)) and not isinstance(v, bool), "a number"),
    "boolean": (lambda v: isinstance(v, bool), "true or false"),
    "null": (lambda v: v is None, "nothing"),
}


def _words(items):
    items = [str(i) for i in items]
    return items[0] if len(items) == 1 else ", ".join(items[:-1]) + " or " + items[-1]


def describe(node):
    """What `node` accepts, in words ("an integer in 0..230", "a number > 0", ...)."""
    if "enum" in node:
        return _words(node["enum"])
    types = node.get("type", [])
    types = [t for t in ([types] if isinstance(types, str) else types) if t != "null"]
    if types in (["string", "integer", "number"],):
        return "a scalar value"
    text = _words([_TYPES[t][1] for t in types])
    if "string" in types and node.get("minLength"):
        text = "a non-empty string"
    if "minimum" in node and "maximum" in node:
        text += f" in {node['minimum']}..{node['maximum']}"
    elif "minimum" in node:
        text += f" >= {node['minimum']}"
    elif "exclusiveMinimum" in node:
        text += f" > {node['exclusiveMinimum']}"
    return text


def validate(value, node, path=""):
    """Checks `value` against `node`; returns it with the defaults of absent keys filled in.
    Raises SchemaError at the first value that breaks a rule."""
    def fail(reason):
        raise SchemaError(path, f"{value!r}: {reason}")

    if "enum" in node and value not in node["enum"]:
        fail(f"expected {describe(node)}")
    types = node.get("type")
    if types is not None:
        types = [types] if isinstance(types, str) else types
        if not any(_TYPES[t][0](value) for t in types):
            fail(f"expected {describe(node)}")
    if isinstance(value, str):
        if len(value) < node.get("minLength", 0):
            fail(f"expected {describe(node)}")
        if "pattern" in node and not re.fullmatch(node["pattern"], value):
            fail(f"expected {node['pattern_text']}")
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        if ("minimum" in node and value < node["minimum"]) or (
                "maximum" in node and value > node["maximum"]) or (
                "exclusiveMinimum" in node and value <= node["exclusiveMinimum"]):
            fail(f"expected {describe(node)}")
    if isinstance(value, dict) and types is not None and "object" in types:
        return _validate_object(value, node, path)
    return value


def _validate_object(value, node, path):
    properties = node.get("properties", {})
    extra = node.get("additionalProperties")
    names = node.get("propertyNames")
    out = {}
    for key, item in value.items():
        key_path = _join(path, key)
        if names is not None and not (isinstance(key, str) and re.fullmatch(names["pattern"], key)):
            raise SchemaError(key_path, f"{key!r}: expected {names['pattern_text']}")
        if key in properties:
            out[key] = validate(item, properties[key], key_path)
        elif extra is not None:
            out[key] = validate(item, extra, key_path)
        else:
            raise SchemaError(key_path, "unknown key (expected one of "
                              f"{', '.join(sorted(properties))})")
    if len(value) < node.get("minProperties", 0):
        raise SchemaError(path, f"{value!r}: expected at least {node['minProperties']} entry")
    for key in node.get("required", []):
        if key not in value:
            raise SchemaError(_join(path, key), "missing key")
    for key, sub in properties.items():
        if key not in out and "default" in sub:
            out[key] = sub["default"]
    return out
