#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""The ROS 2 messages of the pipeline's IDL types: one .msg per struct of idl/*.idl.

  idl_to_msg.py --out ros2/streak_msgs/msg idl/*.idl     write them
  idl_to_msg.py --check ros2/streak_msgs idl/*.idl       exit 1, with a diff, unless the package's
                                                         msg/ and its CMakeLists.txt say exactly that

Each field keeps its name, order and wire type, so the message's CDR (XCDR1, what rmw_fastrtps and
rmw_cyclonedds write) is the IDL struct's byte for byte: every IDL type is @final, which is plain
XCDR1 too. An enum field becomes uint32 (XCDR1 writes an enum as 4 bytes) with the enum's literals
as constants. A construct with no .msg form (union, map, @optional, @key, typedef, bitmask, a type
outside the module streak::msg) stops the generator with the reason, so an IDL change that a ROS 2
message cannot express fails the check instead of silently changing the wire.
"""
import argparse
import difflib
import pathlib
import re
import sys

MODULE = "module streak { module msg {"
PRIMITIVES = {
    "boolean": "bool",
    "octet": "uint8",
    "char": "char",
    "short": "int16",
    "unsigned short": "uint16",
    "long": "int32",
    "unsigned long": "uint32",
    "long long": "int64",
    "unsigned long long": "uint64",
    "float": "float32",
    "double": "float64",
    "string": "string",
}
ENUM_TYPE = "uint32"
UNSUPPORTED = ("union", "map<", "@optional", "@key", "typedef", "bitmask", "bitset", "@mutable",
               "@appendable", "wstring", "long double", "any", "@external")


class IdlError(Exception):
    pass


def split_comment(line):
    code, _, comment = line.partition("//")
    return code.strip(), comment.strip()


def parse_idl(path):
    """(enums {name: [literals]}, structs [(name, doc lines, [(type, name, comment)])])."""
    text = path.read_text()
    if MODULE not in text:
        raise IdlError(f"{path}: no '{MODULE}' (the ROS 2 package streak_msgs maps that module)")
    for word in UNSUPPORTED:
        for number, line in enumerate(text.splitlines(), 1):
            if re.search(r"(^|[^\w])" + re.escape(word) + r"($|[^\w])", split_comment(line)[0]):
                raise IdlError(f"{path}:{number}: '{word}' has no ROS 2 .msg form")
    enums, structs = {}, []
    lines = text.splitlines()
    doc = []
    i = 0
    while i < len(lines):
        code, comment = split_comment(lines[i])
        if not code:  # a comment line joins the doc of what follows; a blank line ends it
            doc = doc + [comment] if "//" in lines[i] else []
            i += 1
            continue
        enum = re.match(r"^(@final\s+)?enum\s+(\w+)\s*\{(.*)$", code)
        struct = re.match(r"^(@final\s+)?struct\s+(\w+)\s*\{$", code)
        if enum:
            body = enum.group(3)
            while "}" not in body:
                i += 1
                body += " " + split_comment(lines[i])[0]
            literals = [x.strip() for x in body.split("}")[0].split(",") if x.strip()]
            if any("=" in x or "@" in x for x in literals):
                raise IdlError(f"{path}: enum {enum.group(2)}: explicit values are not supported")
            enums[enum.group(2)] = literals
            doc = []
        elif struct:
            if not struct.group(1):
                raise IdlError(f"{path}: struct {struct.group(2)} is not @final")
            fields = []
            i += 1
            while True:
                code, comment = split_comment(lines[i])
                if code == "};":
                    break
                if not code:  # a comment continuing the previous field's
                    if fields and comment:
                        fields[-1][2].append(comment)
                    i += 1
                    continue
                field = re.match(r"^(.+?)\s+(\w+)\s*(\[\s*\d+\s*\])?\s*;$", code)
                if not field:
                    raise IdlError(f"{path}:{i + 1}: cannot read the field '{code}'")
                fields.append((field.group(1).strip(), field.group(2) + (field.group(3) or ""),
                               [comment] if comment else []))
                i += 1
            structs.append((struct.group(2), doc, fields))
            doc = []
        else:
            doc = []
        i += 1
    return enums, structs


def msg_type(idl_type, enums, structs, where):
    """The .msg type of an IDL type, and the enum it was (or None)."""
    idl_type = re.sub(r"\s+", " ", idl_type)
    sequence = re.match(r"^sequence<\s*(.+?)\s*(,\s*(\d+)\s*)?>$", idl_type)
    if sequence:
        element, enum = msg_type(sequence.group(1), enums, structs, where)
        if element.endswith("]"):
            raise IdlError(f"{where}: a sequence of sequences has no .msg form")
        return element + (f"[<={sequence.group(3)}]" if sequence.group(3) else "[]"), enum
    bounded = re.match(r"^string<\s*(\d+)\s*>$", idl_type)
    if bounded:
        return f"string<={bounded.group(1)}", None
    if idl_type in PRIMITIVES:
        return PRIMITIVES[idl_type], None
    if idl_type in enums:
        return ENUM_TYPE, idl_type
    if idl_type in structs:
        return idl_type, None
    raise IdlError(f"{where}: type '{idl_type}' has no .msg form (not a primitive, enum or struct "
                   "of streak::msg)")


def messages(idl_paths):
    """{Name: .msg text} of every struct in the IDL files."""
    parsed = [(path, *parse_idl(path)) for path in idl_paths]
    enums = {name: literals for _, file_enums, _ in parsed for name, literals in file_enums.items()}
    struct_names = {name for _, _, file_structs in parsed for name, _, _ in file_structs}
    out = {}
    for path, _, file_structs in parsed:
        for name, doc, fields in file_structs:
            lines = [f"# {name}: generated from idl/{path.name} by ros2/idl_to_msg.py; do not edit "
                     "(ctest ros2_msgs_match_idl)."]
            lines += [f"# {d}" if d else "#" for d in doc]
            body, used = [], []
            for idl_type, field, comment in fields:
                array = re.match(r"^(\w+)\[\s*(\d+)\s*\]$", field)
                field_name = array.group(1) if array else field
                where = f"{path.name}: {name}.{field_name}"
                if not re.match(r"^[a-z][a-z0-9]*(_[a-z0-9]+)*$", field_name):
                    raise IdlError(f"{where}: ROS 2 field names are lower snake_case")
                ros_type, enum = msg_type(idl_type, enums, struct_names, where)
                if array:
                    if ros_type.endswith("]"):
                        raise IdlError(f"{where}: an array of sequences has no .msg form")
                    ros_type += f"[{array.group(2)}]"
                if enum:
                    if enum not in used:
                        used.append(enum)
                    comment = [f"{enum}: {', '.join(enums[enum])}"] + comment
                text = f"{ros_type} {field_name}"
                if comment:
                    text += "  # " + " ".join(comment)
                body.append(text)
            for enum in used:
                lines.append("")
                lines.append(f"# enum {enum} (IDL), written as {ENUM_TYPE} like an XCDR1 enum")
                lines += [f"{ENUM_TYPE} {literal}={value}"
                          for value, literal in enumerate(enums[enum])]
            lines.append("")
            lines += body
            out[name] = "\n".join(lines) + "\n"
    return out


def cmake_messages(cmake_text):
    return set(re.findall(r'"msg/(\w+)\.msg"', cmake_text))


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    mode = parser.add_mutually_exclusive_group(required=True)
    mode.add_argument("--out", type=pathlib.Path, help="write the .msg files into this folder")
    mode.add_argument("--check", type=pathlib.Path, help="the package folder to check")
    parser.add_argument("idl", nargs="+", type=pathlib.Path)
    args = parser.parse_args()
    try:
        generated = messages(args.idl)
    except IdlError as error:
        print(f"idl_to_msg: {error}", file=sys.stderr)
        return 1
    if args.out:
        args.out.mkdir(parents=True, exist_ok=True)
        for name, text in generated.items():
            (args.out / f"{name}.msg").write_text(text)
        print(f"idl_to_msg: {len(generated)} messages in {args.out}")
        return 0
    failures = []
    msg_dir = args.check / "msg"
    stored = {p.stem: p.read_text() for p in msg_dir.glob("*.msg")}
    for name in sorted(set(generated) | set(stored)):
        if name not in stored:
            failures.append(f"{msg_dir}/{name}.msg is missing")
        elif name not in generated:
            failures.append(f"{msg_dir}/{name}.msg has no IDL struct")
        elif stored[name] != generated[name]:
            diff = difflib.unified_diff(stored[name].splitlines(), generated[name].splitlines(),
                                        f"{name}.msg (stored)", f"{name}.msg (from the IDL)",
                                        lineterm="")
            failures.append("\n".join(diff))
    listed = cmake_messages((args.check / "CMakeLists.txt").read_text())
    if listed != set(generated):
        failures.append(f"{args.check}/CMakeLists.txt lists {sorted(listed)}, the IDL has "
                        f"{sorted(generated)}")
    if failures:
        print("\n".join(failures))
        print(f"idl_to_msg: the ROS 2 messages differ from the IDL; regenerate them: python3 "
              f"ros2/idl_to_msg.py --out {msg_dir} idl/*.idl")
        return 1
    print(f"idl_to_msg: {len(generated)} messages match the IDL")
    return 0


if __name__ == "__main__":
    sys.exit(main())
