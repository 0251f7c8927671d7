// OMG IDL (the subset of idl/impedance.idl: modules, structs, enums, fixed arrays, bounded
// strings) and its CDR, little-endian with XCDR1 alignment, decoded without any library: each
// value aligned to its own size (8 for 64-bit types), counted from after the 4-byte
// encapsulation header. Used by live.js; plain JavaScript, no build step.
"use strict";

const PRIMITIVES = {
  boolean: 1, octet: 1, char: 1, int8: 1, uint8: 1, int16: 2, uint16: 2, short: 2,
  "unsigned short": 2, int32: 4, uint32: 4, long: 4, "unsigned long": 4, float: 4,
  int64: 8, uint64: 8, "long long": 8, "unsigned long long": 8, double: 8,
};

/** Parses IDL text into {"mod::Name": {kind: "struct", fields: [...]} | {kind: "enum", ...}}. */
function parseIdl(text) {
  const src = text.replace(/\/\*[\s\S]*?\*\//g, " ").replace(/\/\/[^\n]*/g, " ")
    .replace(/@[A-Za-z_]+(\([^)]*\))?/g, " ");
  const tokens = src.match(/[A-Za-z_][A-Za-z_0-9]*|::|\d+|[{}<>;\[\],=]/g) || [];
  const types = {};
  let i = 0;
  const scope = [];
  const expect = (t) => {
    if (tokens[i] !== t) throw new Error(`IDL: expected ${t}, got ${tokens[i]}`);
    i++;
  };
  const typeName = () => {
    let name = tokens[i++];
    if (name === "unsigned") name += " " + tokens[i++];
    if (name === "long" && tokens[i] === "long") { name += " long"; i++; }
    if (name === "unsigned long" && tokens[i] === "long") { name += " long"; i++; }
    if (name === "string") {
      if (tokens[i] === "<") { i++; i++; expect(">"); }
      return { kind: "string" };
    }
    while (tokens[i] === "::") { i++; name += "::" + tokens[i++]; }
    if (PRIMITIVES[name]) return { kind: "primitive", name };
    return { kind: "named", name, scope: scope.slice() };
  };
  const definitions = () => {
    while (i < tokens.length && tokens[i] !== "}") {
      const word = tokens[i++];
      if (word === "module") {
        scope.push(tokens[i++]);
        expect("{");
        definitions();
        expect("}");
        scope.pop();
      } else if (word === "struct") {
        const name = [...scope, tokens[i++]].join("::");
        expect("{");
        const fields = [];
        while (tokens[i] !== "}") {
          const type = typeName();
          const field = tokens[i++].replace(/^_/, "");  // the IDL escape of a keyword
          const dims = [];
          while (tokens[i] === "[") { i++; dims.push(Number(tokens[i++])); expect("]"); }
          expect(";");
          fields.push({ name: field, type, dims });
        }
        expect("}");
        types[name] = { kind: "struct", fields };
      } else if (word === "enum") {
        const name = [...scope, tokens[i++]].join("::");
        expect("{");
        const values = [];
        while (tokens[i] !== "}") {
          const v = tokens[i++];
          if (v !== ",") values.push(v);
        }
        expect("}");
        types[name] = { kind: "enum", values };
      } else if (word === ";") {
        continue;
      } else {
        while (i < tokens.length && tokens[i] !== ";") i++;  // typedef, const: not needed here
      }
      if (tokens[i] === ";") i++;
    }
  };
  definitions();
  return types;
}

/** Resolves a named type from the scope it was used in, innermost first. */
function resolve(types, type) {
  for (let n = type.scope.length; n >= 0; n--) {
    const full = [...type.scope.slice(0, n), type.name].join("::");
    if (types[full]) return types[full];
  }
  throw new Error(`IDL: unknown type ${type.name}`);
}

/** Decodes one CDR sample (with its encapsulation header) of `typeName`. */
function decodeCdr(types, typeName, buffer) {
  const view = new DataView(buffer.buffer, buffer.byteOffset, buffer.byteLength);
  if (view.getUint8(1) !== 0x01) throw new Error("CDR: only little-endian CDR is read here");
  let at = 4;
  const align = (n) => { at = 4 + Math.ceil((at - 4) / n) * n; };
  const primitive = (name) => {
    const size = PRIMITIVES[name];
    align(size);
    let v;
    switch (name) {
      case "boolean": v = view.getUint8(at) !== 0; break;
      case "octet": case "uint8": case "char": v = view.getUint8(at); break;
      case "int8": v = view.getInt8(at); break;
      case "int16": case "short": v = view.getInt16(at, true); break;
      case "uint16": case "unsigned short": v = view.getUint16(at, true); break;
      case "int32": case "long": v = view.getInt32(at, true); break;
      case "uint32": case "unsigned long": v = view.getUint32(at, true); break;
      case "float": v = view.getFloat32(at, true); break;
      case "double": v = view.getFloat64(at, true); break;
      case "int64": case "long long": v = Number(view.getBigInt64(at, true)); break;
      default: v = Number(view.getBigUint64(at, true));
    }
    at += size;
    return v;
  };
  const one = (type) => {
    if (type.kind === "primitive") return primitive(type.name);
    if (type.kind === "string") {
      const n = primitive("uint32");
      const bytes = new Uint8Array(buffer.buffer, buffer.byteOffset + at, Math.max(0, n - 1));
      at += n;
      return new TextDecoder().decode(bytes);
    }
    const t = resolve(types, type);
    if (t.kind === "enum") return t.values[primitive("uint32")] ?? "?";
    return struct(t);
  };
  const struct = (t) => {
    const out = {};
    for (const f of t.fields) {
      if (f.dims.length === 0) {
        out[f.name] = one(f.type);
      } else {
        const count = f.dims.reduce((a, b) => a * b, 1);
        out[f.name] = Array.from({ length: count }, () => one(f.type));
      }
    }
    return out;
  };
  return struct(resolve(types, { name: typeName, scope: [] }));
}

if (typeof module !== "undefined") module.exports = { parseIdl, decodeCdr };
