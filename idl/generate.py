#!/usr/bin/env python3
"""Generates the contract's C++ code from idl/impedance.idl and idl/contract.yaml.

Run by CMake at build time (components/contract/CMakeLists.txt); the output lives in the build
tree only. It writes, under --out:

  include/imp/contract/messages.h  value structs (imp::msg), MessageType, MessageTraits,
                                   StructTraits (field names, member pointers, string bounds),
                                   the X-macro IMP_MSG_FOR_EACH_MESSAGE and VisitMessageType
  include/imp/contract/topics.h    topic names and table, QoS classes, components, stop order
  src/idl_text.cc                  the IDL text (MCAP "omgidl" schema data)
  transport/fastdds_convert.cc     value struct <-> fastddsgen class, for every message
  transport/cyclone_convert.cc     value struct <-> idlc C struct, for every message

Only the IDL subset both vendors agree on is accepted: one module of enums (enumerators prefixed
with the enum's name, values from 0 in order) and @final structs whose members are primitive types,
fixed-size arrays of primitives, bounded strings, earlier enums and earlier structs. Anything else
is an error "FILE:LINE: error: WHAT" (exit status 2), like a compiler's.
"""

import argparse
import os
import re
import sys

import yaml


class GenerateError(Exception):
    """An error in an input file, worded "FILE:LINE: error: WHAT"."""

    def __init__(self, path, line, what):
        super().__init__(f"{path}:{line}: error: {what}")


# IDL primitive type -> (C++ value type, C type of idlc, default initialiser).
PRIMITIVES = {
    "boolean": ("bool", "bool", " = false"),
    "octet": ("std::uint8_t", "uint8_t", " = 0"),
    "int8": ("std::int8_t", "int8_t", " = 0"),
    "uint8": ("std::uint8_t", "uint8_t", " = 0"),
    "int16": ("std::int16_t", "int16_t", " = 0"),
    "uint16": ("std::uint16_t", "uint16_t", " = 0"),
    "int32": ("std::int32_t", "int32_t", " = 0"),
    "uint32": ("std::uint32_t", "uint32_t", " = 0"),
    "int64": ("std::int64_t", "int64_t", " = 0"),
    "uint64": ("std::uint64_t", "uint64_t", " = 0"),
    "float": ("float", "float", " = 0.0f"),
    "double": ("double", "double", " = 0.0"),
}

# Words of IDL this generator knows but does not accept, with the reason.
UNSUPPORTED = {
    "sequence": "sequences are not supported (use a fixed-size array)",
    "wstring": "wide strings are not supported (use string<N>)",
    "union": "unions are not supported",
    "typedef": "typedefs are not supported",
    "const": "constants are not supported",
    "map": "maps are not supported",
    "any": "'any' is not supported",
    "long": "use the explicit-width types (int32, int64, ...)",
    "short": "use the explicit-width types (int16, uint16, ...)",
    "unsigned": "use the explicit-width types (uint16, uint32, ...)",
    "char": "char is not supported (use uint8 or string<N>)",
    "wchar": "wchar is not supported",
    "fixed": "fixed-point types are not supported",
    "bitset": "bitsets are not supported",
    "bitmask": "bitmasks are not supported",
    "interface": "interfaces are not supported",
}

# --------------------------------------------------------------------------------------------------
# IDL


class Token:
    def __init__(self, kind, text, line):
        self.kind, self.text, self.line = kind, text, line

    def __repr__(self):
        return f"{self.kind}:{self.text}@{self.line}"


TOKEN_RE = re.compile(
    r"(?P<ws>[ \t\r]+)|(?P<nl>\n)|(?P<lc>//[^\n]*)|(?P<bc>/\*.*?\*/)|(?P<num>\d+)"
    r"|(?P<id>[A-Za-z_][A-Za-z0-9_]*)|(?P<ann>@[A-Za-z_][A-Za-z0-9_]*)"
    r"|(?P<dir>#[^\n]*)|(?P<p>::|[{};<>\[\],()=])",
    re.S,
)


def tokenize(path, text):
    """Tokens and comments (kind 'comment', text without //), each with its line number."""
    tokens, line, pos = [], 1, 0
    while pos < len(text):
        m = TOKEN_RE.match(text, pos)
        if not m:
            raise GenerateError(path, line, f"unexpected character {text[pos]!r}")
        kind, value = m.lastgroup, m.group()
        if kind == "lc":
            tokens.append(Token("comment", value[2:].strip(), line))
        elif kind == "bc":
            for k, part in enumerate(value[2:-2].split("\n")):
                tokens.append(Token("comment", part.strip(" *\t"), line + k))
        elif kind == "dir":
            raise GenerateError(path, line, f"preprocessor directives are not supported: {value}")
        elif kind not in ("ws", "nl"):
            tokens.append(Token(kind, value, line))
        line += value.count("\n")
        pos = m.end()
    return tokens


class Field:
    """One struct member: IDL name (maybe escaped with '_'), C++ name, type, array length, bound."""

    def __init__(self, idl_name, type_name, line):
        self.idl_name = idl_name
        self.name = idl_name[1:] if idl_name.startswith("_") else idl_name
        self.type = type_name  # a PRIMITIVES key, "string", an enum or a struct name
        self.line = line
        self.array = None  # length of a fixed-size array
        self.bound = None  # bound of a string<N>
        self.enum = False  # the type is an enum
        self.doc = []


class Struct:
    def __init__(self, name, line, doc):
        self.name, self.line, self.doc = name, line, doc
        self.fields = []
        self.nested = False  # used as a member of another struct: not a message


class Enum:
    """An IDL enum: its name, enumerators (IDL names, value = position) and their comments."""

    def __init__(self, name, line, doc):
        self.name, self.line, self.doc = name, line, doc
        self.enumerators = []  # (IDL name, comment lines)

    def prefix(self):
        """'Mode' -> 'MODE_', 'SafetyEvent' -> 'SAFETY_EVENT_'."""
        return re.sub(r"(?<=[a-z0-9])(?=[A-Z])", "_", self.name).upper() + "_"

    def short(self, enumerator):
        """'MODE_SAFE_STOP' -> 'safe_stop': the text name (logs, JSON, the law registry)."""
        return enumerator[len(self.prefix()):].lower()


class Module:
    def __init__(self, name):
        self.name = name
        self.structs = []
        self.enums = []

    def struct(self, name):
        return next((s for s in self.structs if s.name == name), None)

    def enum(self, name):
        return next((e for e in self.enums if e.name == name), None)

    def messages(self):
        return [s for s in self.structs if not s.nested]


class Parser:
    def __init__(self, path, text):
        self.path = path
        self.all = tokenize(path, text)
        self.tokens = [t for t in self.all if t.kind != "comment"]
        self.i = 0

    def error(self, what, token=None):
        token = token or self.peek()
        return GenerateError(self.path, token.line if token else self.last_line(), what)

    def last_line(self):
        return self.all[-1].line if self.all else 1

    def peek(self, k=0):
        j = self.i + k
        return self.tokens[j] if j < len(self.tokens) else None

    def next(self, what):
        t = self.peek()
        if t is None:
            raise GenerateError(self.path, self.last_line(), f"unexpected end of file, expected {what}")
        self.i += 1
        return t

    def expect(self, text):
        t = self.next(f"'{text}'")
        if t.text != text:
            raise self.error(f"expected '{text}', got '{t.text}'", t)
        return t

    def identifier(self, what):
        t = self.next(what)
        if t.kind != "id":
            raise self.error(f"expected {what}, got '{t.text}'", t)
        return t

    def comments_before(self, line):
        """The block of comment lines that ends on the line just above `line`."""
        by_line = {t.line: t.text for t in self.all if t.kind == "comment"}
        code_lines = {t.line for t in self.tokens}
        block, k = [], line - 1
        while k in by_line and k not in code_lines:
            block.insert(0, by_line[k])
            k -= 1
        return block

    def comment_on(self, line):
        """A trailing comment on `line` (after code)."""
        return [t.text for t in self.all if t.kind == "comment" and t.line == line]

    def parse(self):
        t = self.next("'module'")
        if t.text != "module":
            raise self.unsupported_top(t)
        module = Module(self.identifier("a module name").text)
        self.expect("{")
        while True:
            t = self.peek()
            if t is None:
                raise GenerateError(self.path, self.last_line(), "unexpected end of file, expected '}'")
            if t.text == "}":
                break
            if t.text == "enum":
                module.enums.append(self.parse_enum(module))
            else:
                module.structs.append(self.parse_struct(module))
        self.expect("}")
        self.expect(";")
        if self.peek() is not None:
            raise self.error("only one module is supported")
        if not module.structs:
            raise GenerateError(self.path, t.line, f"module {module.name} declares no struct")
        return module

    def unsupported_top(self, t):
        if t.text in UNSUPPORTED:
            return self.error(UNSUPPORTED[t.text], t)
        return self.error(f"expected 'module', got '{t.text}'", t)

    def parse_enum(self, module):
        first = self.expect("enum")
        name = self.identifier("an enum name")
        if module.enum(name.text) or module.struct(name.text):
            raise self.error(f"type {name.text} is declared twice", name)
        enum = Enum(name.text, name.line, self.comments_before(first.line))
        self.expect("{")
        while True:
            t = self.next("an enumerator")
            if t.kind == "ann":
                raise self.error(f"annotation {t.text} is not supported (enumerators take the "
                                 "values 0, 1, ... in order)", t)
            if t.kind != "id":
                raise self.error(f"expected an enumerator, got '{t.text}'", t)
            if not t.text.startswith(enum.prefix()) or len(t.text) == len(enum.prefix()):
                raise self.error(f"enumerator {t.text} of {enum.name} must start with "
                                 f"{enum.prefix()} (IDL puts enumerators in the module's scope)", t)
            if not re.fullmatch(r"[A-Z][A-Z0-9_]*", t.text):
                raise self.error(f"enumerator {t.text}: expected UPPER_CASE", t)
            if any(e == t.text for e, _ in enum.enumerators):
                raise self.error(f"enumerator {t.text} is declared twice", t)
            enum.enumerators.append((t.text, self.comments_before(t.line) + self.comment_on(t.line)))
            sep = self.next("',' or '}'")
            if sep.text == "}":
                break
            if sep.text != ",":
                raise self.error(f"expected ',' or '}}', got '{sep.text}'", sep)
        self.expect(";")
        return enum

    def parse_struct(self, module):
        annotations = []
        first = self.peek()
        while self.peek().kind == "ann":
            annotations.append(self.next("an annotation"))
        t = self.next("'struct'")
        if t.text != "struct":
            if t.text in UNSUPPORTED:
                raise self.error(UNSUPPORTED[t.text], t)
            raise self.error(f"expected 'struct', got '{t.text}'", t)
        name = self.identifier("a struct name")
        names = [a.text for a in annotations]
        for a in annotations:
            if a.text != "@final":
                raise self.error(f"annotation {a.text} is not supported (every struct is @final)", a)
        if "@final" not in names:
            raise self.error(f"struct {name.text} must be @final (Fast DDS and Cyclone DDS then "
                             "agree on the XCDR1 layout)", name)
        if module.struct(name.text) or module.enum(name.text):
            raise self.error(f"type {name.text} is declared twice", name)
        struct = Struct(name.text, name.line, self.comments_before(first.line))
        self.expect("{")
        while self.peek() is not None and self.peek().text != "}":
            struct.fields.append(self.parse_field(module, struct))
        self.expect("}")
        self.expect(";")
        if not struct.fields:
            raise self.error(f"struct {struct.name} has no members", name)
        return struct

    def parse_field(self, module, struct):
        t = self.next("a member type")
        if t.kind == "ann":
            raise self.error(f"member annotation {t.text} is not supported", t)
        if t.text in UNSUPPORTED:
            raise self.error(UNSUPPORTED[t.text], t)
        bound = None
        if t.text == "string":
            if self.peek() is None or self.peek().text != "<":
                raise self.error("unbounded strings are not supported: give the bound, string<N>", t)
            self.expect("<")
            n = self.next("a string bound")
            if n.kind != "num" or int(n.text) <= 0:
                raise self.error(f"the bound of a string must be a positive number, got '{n.text}'", n)
            bound = int(n.text)
            self.expect(">")
        elif t.text not in PRIMITIVES:
            if t.kind != "id":
                raise self.error(f"expected a member type, got '{t.text}'", t)
            nested = module.struct(t.text)
            if nested is None and module.enum(t.text) is None:
                raise self.error(f"unknown type '{t.text}'", t)
            if nested is not None:
                nested.nested = True
        name = self.identifier("a member name")
        field = Field(name.text, t.text, t.line)
        field.bound = bound
        field.enum = module.enum(t.text) is not None
        if any(f.name.lower() == field.name.lower() for f in struct.fields):
            raise self.error(f"member {field.name} is declared twice in {struct.name}", name)
        if self.peek() is not None and self.peek().text == "[":
            self.expect("[")
            n = self.next("an array length")
            if n.kind != "num" or int(n.text) <= 0:
                raise self.error(f"an array length must be a positive number, got '{n.text}'", n)
            field.array = int(n.text)
            self.expect("]")
            if self.peek() is not None and self.peek().text == "[":
                raise self.error("multi-dimensional arrays are not supported")
            if t.text not in PRIMITIVES:
                raise self.error(f"arrays of {t.text} are not supported (only of primitive types)", t)
        self.expect(";")
        field.doc = self.comments_before(t.line) + self.comment_on(t.line)
        return field


def parse_idl(path):
    with open(path, encoding="utf-8") as f:
        text = f.read()
    return Parser(path, text).parse(), text


# --------------------------------------------------------------------------------------------------
# contract.yaml


class LineLoader(yaml.SafeLoader):
    """Records the line of every mapping as the key '__line__'."""


def _mapping_with_line(loader, node):
    mapping = loader.construct_mapping(node, deep=True)
    mapping["__line__"] = node.start_mark.line + 1
    return mapping


LineLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _mapping_with_line)


def camel(name):
    """'safe-stop' -> 'SafeStop', 'joint_io' -> 'JointIo'."""
    return "".join(part[:1].upper() + part[1:] for part in re.split(r"[-_/ ]", name) if part)


def topic_constant(name):
    """'imp/joint_state' -> 'kJointState'."""
    return "k" + camel(name.rsplit("/", 1)[-1])


def top_key_lines(text):
    """{key: line} of the top-level mapping's keys of a YAML text already loaded once."""
    root = yaml.compose(text, Loader=yaml.SafeLoader)
    if not isinstance(root, yaml.MappingNode):
        return {}
    return {k.value: k.start_mark.line + 1 for k, _ in root.value}


def check_stop_order(path, doc, line):
    """The contract's stop order: a list naming every component and device box exactly once."""
    with open(path, encoding="utf-8") as f:
        lines = top_key_lines(f.read())
    for key in ("device_boxes", "stop_order"):
        if key not in doc:
            raise GenerateError(path, line, f"missing key '{key}'")
        if not isinstance(doc[key], list) or not all(isinstance(n, str) for n in doc[key]):
            raise GenerateError(path, lines.get(key, line), f"'{key}' must be a list of names")
    processes = list(doc["components"]) + list(doc["device_boxes"])
    where = lines.get("stop_order", line)
    order = doc["stop_order"]
    for name in order:
        if name not in processes:
            raise GenerateError(path, where, f"stop_order: unknown process '{name}' (expected "
                                f"a component or device box: {', '.join(processes)})")
        if order.count(name) > 1:
            raise GenerateError(path, where, f"stop_order: '{name}' is named {order.count(name)} "
                                "times (every component and device box exactly once)")
    missing = [name for name in processes if name not in order]
    if missing:
        raise GenerateError(path, where, f"stop_order: {', '.join(missing)} missing (every "
                            "component and device box exactly once)")
    return order


def load_contract(path, module):
    with open(path, encoding="utf-8") as f:
        try:
            doc = yaml.load(f, Loader=LineLoader)
        except yaml.YAMLError as e:
            mark = getattr(e, "problem_mark", None)
            raise GenerateError(path, mark.line + 1 if mark else 1, f"not valid YAML: {e}")
    if not isinstance(doc, dict):
        raise GenerateError(path, 1, "expected a mapping at the top level")
    line = doc.get("__line__", 1)

    def need(key, kind):
        if key not in doc:
            raise GenerateError(path, line, f"missing key '{key}'")
        if not isinstance(doc[key], kind):
            raise GenerateError(path, line, f"'{key}' must be a {kind.__name__}")
        return doc[key]

    contract = {
        "components": need("components", list),
        "qos_classes": need("qos_classes", list),
        "qos_keys": need("qos_keys", list),
        "topics": need("topics", list),
    }
    messages = {s.name for s in module.messages()}
    names = set()
    for t in contract["topics"]:
        tl = t.get("__line__", line) if isinstance(t, dict) else line
        if not isinstance(t, dict) or set(t) - {"__line__"} != {"name", "type", "qos", "writers"}:
            raise GenerateError(path, tl, "a topic has exactly the keys name, type, qos, writers")
        if t["type"] not in messages:
            raise GenerateError(path, tl, f"topic {t['name']}: type {t['type']} is not a message "
                                f"of {module.name} (one of {', '.join(sorted(messages))})")
        if t["qos"] not in contract["qos_classes"]:
            raise GenerateError(path, tl, f"topic {t['name']}: unknown QoS class {t['qos']}")
        if not isinstance(t["writers"], int) or t["writers"] < 1:
            raise GenerateError(path, tl, f"topic {t['name']}: writers must be a positive integer")
        if not isinstance(t["name"], str) or not re.fullmatch(r"[a-z0-9_]+(/[a-z0-9_]+)*", t["name"]):
            raise GenerateError(path, tl, f"topic name {t['name']!r}: expected a/b_c (lower case)")
        constant = topic_constant(t["name"])
        if constant in names:
            raise GenerateError(path, tl, f"topic {t['name']}: a second topic named {constant}")
        names.add(constant)
    for key in ("modes", "commands"):
        if key in doc:
            raise GenerateError(path, line, f"'{key}' is declared in the IDL now (enum "
                                f"{'Mode' if key == 'modes' else 'Command'})")
    contract["stop_order"] = check_stop_order(path, doc, line)
    contract["publishers"] = topic_publishers(path, doc, line, contract)
    return contract


def topic_publishers(path, doc, line, contract):
    """{topic: [identity, ...]} of the `access:` table: who may publish each topic by name (the
    components with `all:` added; identities allowed "*" — the bridge — are left out, they only
    forward). Without an `access:` table every topic's list is empty (unknown)."""
    access = doc.get("access")
    if access is None:
        return {t["name"]: [] for t in contract["topics"]}
    where = access.get("__line__", line) if isinstance(access, dict) else line
    if not isinstance(access, dict) or "all" not in access:
        raise GenerateError(path, where, "access: expected a mapping with an 'all' entry")
    known = {t["name"] for t in contract["topics"]}
    rules = {}
    for identity, rule in access.items():
        if identity == "__line__":
            continue
        rl = rule.get("__line__", where) if isinstance(rule, dict) else where
        if not isinstance(rule, dict) or not isinstance(rule.get("publish"), list):
            raise GenerateError(path, rl, f"access: {identity}: expected {{publish: [...], ...}}")
        for topic in rule["publish"]:
            if topic != "*" and topic not in known:
                raise GenerateError(path, rl, f"access: {identity}: unknown topic {topic!r}")
        rules[identity] = rule["publish"]
    common = rules.pop("all")
    publishers = {name: [] for name in known}
    for identity, publish in rules.items():
        topics = publish + (common if identity in contract["components"] else [])
        for topic in topics:
            if topic != "*" and identity not in publishers[topic]:
                publishers[topic].append(identity)
    return publishers


# --------------------------------------------------------------------------------------------------
# C++ output

BANNER = "// Generated by idl/generate.py from {sources}: do not edit.\n"


def cxx_type(field):
    if field.type == "string":
        return "std::string"
    base = PRIMITIVES[field.type][0] if field.type in PRIMITIVES else field.type
    return f"std::array<{base}, {field.array}>" if field.array else base


def cxx_default(field):
    if field.array or field.enum:
        return "{}"
    if field.type in PRIMITIVES:
        return PRIMITIVES[field.type][2]
    return ""


def bound_constant(field):
    return f"k{camel(field.name)}MaxLength"


def doc_lines(lines, indent=""):
    return "".join(f"{indent}/// {text}\n".replace("/// \n", "///\n") for text in lines)


def emit_messages_h(module, sources):
    out = [BANNER.format(sources=sources), "#pragma once\n\n"]
    out.append("// The value types of the messages: plain structs that the rest of the code base\n"
               "// sees; each DDS backend converts them to and from its generated types.\n\n")
    out.append("#include <array>\n#include <cstddef>\n#include <cstdint>\n#include <optional>\n"
               "#include <string>\n#include <string_view>\n#include <tuple>\n\n"
               "#include \"imp/error.h\"\n\nnamespace imp::msg {\n\n")
    out.append(emit_enums(module))
    for s in module.structs:
        out.append(doc_lines(s.doc))
        out.append(f"struct {s.name} {{\n")
        for f in s.fields:
            if f.bound is not None:
                out.append(f"  /// Bound of {f.name} (characters, without terminator): string<{f.bound}>.\n")
                out.append(f"  static constexpr std::size_t {bound_constant(f)} = {f.bound};\n")
        for f in s.fields:
            out.append(doc_lines(f.doc, "  "))
            out.append(f"  {cxx_type(f)} {f.name}{cxx_default(f)};\n")
        out.append("};\n\n")
    msgs = module.messages()
    out.append("/// Identifies a message type across the type-erased backend boundary.\n")
    out.append("enum class MessageType {\n")
    out.extend(f"  k{m.name},\n" for m in msgs)
    out.append("};\n\n")
    out.append(f"/// Every MessageType, in IDL declaration order.\n"
               f"inline constexpr std::array<MessageType, {len(msgs)}> kAllMessageTypes = {{\n")
    out.extend(f"    MessageType::k{m.name},\n" for m in msgs)
    out.append("};\n\n")
    out.append("/// Calls X(Type) for every message type, in IDL declaration order.\n")
    out.append("#define IMP_MSG_FOR_EACH_MESSAGE(X) " + " ".join(f"X({m.name})" for m in msgs) + "\n\n")
    out.append("/// One member of a struct: its name, member pointer and string bound (0: none).\n"
               "template <class S, class M>\nstruct Field {\n  using Type = M;\n"
               "  const char* name;\n  M S::*member;\n  std::size_t max_length;\n};\n\n")
    out.append("/// The IDL name and the members (in IDL order) of a struct, nested ones included.\n"
               "template <class S>\nstruct StructTraits;\n\n")
    for s in module.structs:
        out.append(f"template <>\nstruct StructTraits<{s.name}> {{\n")
        out.append(f"  static constexpr const char* kTypeName = \"{module.name}::{s.name}\";\n")
        out.append("  static constexpr auto kFields = std::make_tuple(\n")
        items = []
        for f in s.fields:
            items.append(f"      Field<{s.name}, {cxx_type(f)}>{{\"{f.name}\", &{s.name}::{f.name}, "
                         f"{f.bound or 0}}}")
        out.append(",\n".join(items) + ");\n};\n\n")
    out.append("/// Calls `f(field)` for every Field of struct S, in IDL order.\n"
               "template <class S, class F>\nvoid ForEachField(F&& f) {\n"
               "  std::apply([&](const auto&... field) { (f(field), ...); }, "
               "StructTraits<S>::kFields);\n}\n\n")
    out.append("/// Maps a message value type to its MessageType tag and its IDL type name.\n"
               "template <class T>\nstruct MessageTraits;\n\n")
    for m in msgs:
        out.append(f"template <>\nstruct MessageTraits<{m.name}> {{\n"
                   f"  static constexpr MessageType kType = MessageType::k{m.name};\n"
                   f"  static constexpr const char* kTypeName = \"{module.name}::{m.name}\";\n}};\n\n")
    out.append("/// Carries a value type through a generic lambda.\ntemplate <class T>\n"
               "struct TypeTag {\n  using type = T;\n};\n\n")
    out.append("/// Calls `f(TypeTag<V>{})` with the value type V that `type` names; throws imp::Error\n"
               "/// for a value outside the enum.\ntemplate <class F>\n"
               "decltype(auto) VisitMessageType(MessageType type, F&& f) {\n  switch (type) {\n")
    for m in msgs:
        out.append(f"    case MessageType::k{m.name}:\n      return f(TypeTag<{m.name}>{{}});\n")
    out.append("  }\n  throw Error(\"unknown message type \" + "
               "std::to_string(static_cast<int>(type)));\n}\n\n")
    out.append(f"/// IDL type name of `type`, e.g. \"{module.name}::{msgs[0].name}\".\n"
               "inline std::string_view TypeName(MessageType type) {\n"
               "  return VisitMessageType(type, [](auto tag) -> std::string_view {\n"
               "    return MessageTraits<typename decltype(tag)::type>::kTypeName;\n  });\n}\n\n")
    out.append("/// The MessageType whose IDL type name is `name`; nullopt if none.\n"
               "inline std::optional<MessageType> MessageTypeFromName(std::string_view name) {\n"
               "  for (MessageType type : kAllMessageTypes) {\n"
               "    if (TypeName(type) == name) return type;\n  }\n  return std::nullopt;\n}\n\n")
    out.append("}  // namespace imp::msg\n")
    return "".join(out)


def emit_enums(module):
    """The enums as `enum class E : std::uint32_t` (the wire's 4 bytes), with EnumTraits: IDL
    name, the text name of each value ("safe_stop"), and lookups by value and by name."""
    out = ["/// The IDL name and the text names (the enumerator without its prefix, lower case) of\n"
           "/// an enum; specialised for every enum of the IDL.\ntemplate <class E>\nstruct EnumTraits;\n\n"]
    for e in module.enums:
        out.append(doc_lines(e.doc))
        out.append(f"enum class {e.name} : std::uint32_t {{\n")
        for value, (enumerator, doc) in enumerate(e.enumerators):
            note = f"  ///< {enumerator}" + (f": {' '.join(doc)}" if doc else "")
            out.append(f"  k{camel(e.short(enumerator))} = {value},{note}\n")
        out.append("};\n\n")
        names = ", ".join(f'"{e.short(n)}"' for n, _ in e.enumerators)
        out.append(f"template <>\nstruct EnumTraits<{e.name}> {{\n"
                   f"  static constexpr const char* kTypeName = \"{module.name}::{e.name}\";\n"
                   f"  static constexpr std::array<const char*, {len(e.enumerators)}> kNames = {{{names}}};\n"
                   "};\n\n")
    out.append("/// Whether `value` is one of E's enumerators (a received value may be any 32-bit number).\n"
               "template <class E>\nconstexpr bool IsValid(E value) {\n"
               "  return static_cast<std::size_t>(value) < EnumTraits<E>::kNames.size();\n}\n\n"
               "/// The text name of `value` (\"safe_stop\"); \"?\" for a value outside the enum.\n"
               "template <class E>\nconstexpr const char* EnumName(E value) {\n"
               "  return IsValid(value) ? EnumTraits<E>::kNames[static_cast<std::size_t>(value)] : \"?\";\n}\n\n"
               "/// The value whose text name is `name`; nullopt if none.\n"
               "template <class E>\nconstexpr std::optional<E> EnumFromName(std::string_view name) {\n"
               "  for (std::size_t i = 0; i < EnumTraits<E>::kNames.size(); ++i) {\n"
               "    if (name == EnumTraits<E>::kNames[i]) return static_cast<E>(i);\n  }\n"
               "  return std::nullopt;\n}\n\n")
    return "".join(out)


def emit_topics_h(contract, sources):
    out = [BANNER.format(sources=sources), "#pragma once\n\n"]
    out.append("// The topics of the system (name, message type, QoS class, writers), the QoS classes\n"
               "// of qos.yaml and the component names (modes and commands: enums of messages.h).\n\n")
    out.append("#include <array>\n#include <cstddef>\n\n#include \"imp/contract/messages.h\"\n\n"
               "namespace imp::contract {\n\n")
    topics = contract["topics"]
    out.append("// Topic names: k + the last part of the name in CamelCase.\n")
    for t in topics:
        out.append(f"inline constexpr const char* {topic_constant(t['name'])} = \"{t['name']}\";"
                   f"  ///< {t['type']}, {t['qos']} QoS\n")
    out.append("\n/// The stream classes of qos.yaml.\nenum class QosClass {\n")
    out.extend(f"  k{camel(c)},\n" for c in contract["qos_classes"])
    out.append("};\n\n")
    out.append(f"/// Every QosClass, in the order of contract.yaml.\n"
               f"inline constexpr std::array<QosClass, {len(contract['qos_classes'])}> kAllQosClasses = {{\n")
    out.extend(f"    QosClass::k{camel(c)},\n" for c in contract["qos_classes"])
    out.append("};\n\n")
    out.append("/// The class's key in qos.yaml (\"periodic\", ...).\n"
               "constexpr const char* QosClassName(QosClass qos_class) {\n  switch (qos_class) {\n")
    for c in contract["qos_classes"]:
        out.append(f"    case QosClass::k{camel(c)}:\n      return \"{c}\";\n")
    out.append("  }\n  return \"?\";\n}\n\n")
    keys = contract["qos_keys"]
    out.append(f"/// The keys one stream class of qos.yaml accepts.\n"
               f"inline constexpr std::array<const char*, {len(keys)}> kQosKeys = {{\n")
    out.extend(f"    \"{k}\",\n" for k in keys)
    out.append("};\n\n")
    out.append("/// One topic of the system.\nstruct TopicInfo {\n  const char* name;\n"
               "  msg::MessageType type;\n  QosClass qos_class;\n"
               "  int system_writers;  ///< writers in the paper's system (imp_run and its five processes)\n"
               "  /// Who contract.yaml's access: lets publish it, comma-separated (components and\n"
               "  /// tools by name, e.g. \"impedance_controller\"); empty: not declared.\n"
               "  const char* publishers;\n"
               "};\n\n")
    out.append(f"/// Every topic, in the order of contract.yaml.\n"
               f"inline constexpr std::array<TopicInfo, {len(topics)}> kTopics = {{{{\n")
    for t in topics:
        out.append(f"    {{\"{t['name']}\", msg::MessageType::k{t['type']}, "
                   f"QosClass::k{camel(t['qos'])}, {t['writers']}, "
                   f"\"{','.join(contract['publishers'][t['name']])}\"}},\n")
    out.append("}};\n\n")
    comps = contract["components"]
    out.append(f"/// The processes of the system (Diagnostics.component, the system YAML's sections).\n"
               f"inline constexpr std::array<const char*, {len(comps)}> kComponents = {{\n")
    out.extend(f"    \"{c}\",\n" for c in comps)
    out.append("};\n\n")
    order = contract["stop_order"]
    out.append(f"/// The order a run's processes are stopped in: contract.yaml's stop_order (every\n"
               f"/// component and device box exactly once, checked by the generator).\n"
               f"inline constexpr std::array<const char*, {len(order)}> kStopOrder = {{\n")
    out.extend(f"    \"{c}\",\n" for c in order)
    out.append("};\n\n}  // namespace imp::contract\n")
    return "".join(out)


def viewer_idl(idl_text):
    """The IDL text with its escaped identifiers written plainly (`_header` -> `header`): OMG IDL
    4.2 §7.2.3.1 drops the leading underscore, fastddsgen and idlc do, but Foxglove's omgidl
    parser keeps it. Comments are left as written; a first comment says what was done."""
    out = ["// idl/impedance.idl as recorded and served (schema version 3): escaped identifiers\n"
           "// (_header, _component) are written without their underscore, as IDL defines them.\n"]
    for line in idl_text.splitlines(keepends=True):
        code, sep, comment = line.partition("//")
        out.append(re.sub(r"(?<![A-Za-z0-9_])_([A-Za-z]\w*)", r"\1", code) + sep + comment)
    return "".join(out)


def emit_idl_text(idl_text, sources):
    idl_text = viewer_idl(idl_text)
    delim = "imp_idl"
    while f"){delim}\"" in idl_text:
        delim += "_"
    return (BANNER.format(sources=sources) + "\n#include \"imp/contract/idl_text.h\"\n\n"
            "namespace imp::contract {\n\nstd::string_view ImpedanceIdl() {\n"
            f"  static constexpr char kText[] = R\"{delim}({idl_text}){delim}\";\n"
            "  return std::string_view(kText, sizeof kText - 1);\n}\n\n}  // namespace imp::contract\n")


def leaves(module, struct, path=()):
    """(path of field names, field) of every non-struct member, nested structs expanded."""
    for f in struct.fields:
        nested = module.struct(f.type)
        if nested is not None and not f.array:
            yield from leaves(module, nested, path + (f.name,))
        else:
            yield path + (f.name,), f


def emit_fastdds(module, sources):
    out = [BANNER.format(sources=sources)]
    out.append("// Member-by-member copies between the value structs and the fastddsgen classes.\n"
               "// Over-long strings throw TransportError instead of being truncated.\n\n"
               "#include \"fastdds/convert.h\"\n#include \"src/common.h\"\n\n"
               "namespace imp::transport::fastdds_backend {\n\n")
    for m in module.messages():
        out.append(f"void ToDds(const msg::{m.name}& in, ::{module.name}::{m.name}& out) {{\n")
        for path, f in leaves(module, m):
            value = "in." + ".".join(path)
            target = "out." + "".join(p + "()." for p in path[:-1]) + path[-1]
            if f.bound is not None:
                owner = module.struct(leaf_owner(module, m, path))
                out.append(f"  detail::CheckLength({value}, msg::{owner.name}::{bound_constant(f)}, "
                           f"\"{'.'.join(path)}\");\n")
            if f.enum:
                value = f"static_cast<::{module.name}::{f.type}>({value})"
            out.append(f"  {target}({value});\n")
        out.append("}\n\n")
        out.append(f"void FromDds(const ::{module.name}::{m.name}& in, msg::{m.name}& out) {{\n")
        for path, f in leaves(module, m):
            value = "in." + "().".join(path) + "()"
            if f.enum:
                value = f"static_cast<msg::{f.type}>({value})"
            suffix = ".to_string()" if f.bound is not None else ""
            out.append(f"  out.{'.'.join(path)} = {value}{suffix};\n")
        out.append("}\n\n")
    out.append("}  // namespace imp::transport::fastdds_backend\n")
    return "".join(out)


def leaf_owner(module, struct, path):
    """Name of the struct that declares the last member of `path`."""
    s = struct
    for name in path[:-1]:
        s = module.struct(next(f.type for f in s.fields if f.name == name))
    return s.name


def cyclone_copy(module, path, f, to_c):
    """The line copying one member: value struct -> idlc C struct (to_c) or back."""
    value, target = "in." + ".".join(path), "out." + ".".join(path)
    if f.bound is not None:
        return (f"  CopyString({value}, {target}, \"{'.'.join(path)}\");\n" if to_c
                else f"  {target} = ReadString({value});\n")
    if f.array:
        return (f"  CopyArray({value}, {target});\n" if to_c
                else f"  {target} = ReadArray({value});\n")
    if f.enum:
        cast = f"::{module.name}_{f.type}" if to_c else f"msg::{f.type}"
        return f"  {target} = static_cast<{cast}>({value});\n"
    return f"  {target} = {value};\n"


def emit_cyclone(module, sources):
    out = [BANNER.format(sources=sources)]
    out.append("// Member-by-member copies between the value structs and the idlc C structs. Bounded\n"
               "// strings are fixed char arrays in C; over-long strings throw TransportError instead\n"
               "// of being truncated.\n\n"
               "#include \"cyclone/convert.h\"\n\nnamespace imp::transport::cyclone_backend {\n\n")
    for m in module.messages():
        cname = f"{module.name}_{m.name}"
        for signature, to_c in ((f"ToC(const msg::{m.name}& in, ::{cname}& out)", True),
                                (f"FromC(const ::{cname}& in, msg::{m.name}& out)", False)):
            out.append(f"void {signature} {{\n")
            out.extend(cyclone_copy(module, path, f, to_c) for path, f in leaves(module, m))
            out.append("}\n\n")
    out.append("}  // namespace imp::transport::cyclone_backend\n")
    return "".join(out)


def write_if_changed(path, text):
    """Leaves an unchanged file alone, so that nothing depending on it recompiles."""
    try:
        with open(path, encoding="utf-8") as f:
            if f.read() == text:
                return
    except FileNotFoundError:
        pass
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--idl", required=True, help="the IDL file (idl/impedance.idl)")
    parser.add_argument("--contract", help="the contract YAML (idl/contract.yaml)")
    parser.add_argument("--out", help="output directory; without it the inputs are only checked")
    args = parser.parse_args(argv)
    try:
        module, idl_text = parse_idl(args.idl)
        contract = load_contract(args.contract, module) if args.contract else None
    except GenerateError as e:
        print(f"generate.py: {e}", file=sys.stderr)
        return 2
    except OSError as e:
        print(f"generate.py: error: {e}", file=sys.stderr)
        return 2
    if args.out is None:
        return 0
    sources = os.path.basename(args.idl)
    files = {
        "include/imp/contract/messages.h": emit_messages_h(module, sources),
        "src/idl_text.cc": emit_idl_text(idl_text, sources),
        "transport/fastdds_convert.cc": emit_fastdds(module, sources),
        "transport/cyclone_convert.cc": emit_cyclone(module, sources),
    }
    if contract is not None:
        files["include/imp/contract/topics.h"] = emit_topics_h(
            contract, f"{sources} and {os.path.basename(args.contract)}")
    for name, text in files.items():
        write_if_changed(os.path.join(args.out, name), text)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
