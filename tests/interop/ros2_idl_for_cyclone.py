#!/usr/bin/python3
"""The IDL files rosidl_adapter generated for rtgnav's interface packages, rewritten for
Eclipse Cyclone DDS's idlc the way ROS 2 names its DDS types: every type moves into a
`dds_` module and gains a trailing `_` (nav_msgs::msg::Odometry becomes
nav_msgs::msg::dds_::Odometry_, what fastddsgen -typeros2 and rmw_cyclonedds put on the
wire), and rosidl's annotations (@verbatim, @unit, @default), which carry no wire
information, are dropped.

    ros2_idl_for_cyclone.py OUT_DIR IDL_ROOT...

Each IDL_ROOT is a package's share/<pkg>/idl directory (holding <pkg>/msg/*.idl); the
rewritten files land in OUT_DIR/<pkg>/msg/ with their #includes intact.
"""
import pathlib
import re
import sys


def strip_annotations(text):
    """Removes every @name (...) annotation, string literals inside it included."""
    out, i = [], 0
    while i < len(text):
        match = re.compile(r"@\w+\s*\(").match(text, i)
        if match is None:
            out.append(text[i])
            i += 1
            continue
        depth, j, quoted = 1, match.end(), False
        while j < len(text) and depth > 0:
            c = text[j]
            if quoted:
                if c == "\\":
                    j += 1
                elif c == '"':
                    quoted = False
            elif c == '"':
                quoted = True
            elif c == "(":
                depth += 1
            elif c == ")":
                depth -= 1
            j += 1
        i = j
    return "".join(out)


def rewrite(text):
    text = strip_annotations(text)
    # References to message types (not to the _Constants modules).
    text = re.sub(r"\b(\w+)::msg::(?!dds_::)(\w+)\b(?<!_Constants)", r"\1::msg::dds_::\2_", text)
    text = re.sub(r"\bstruct (\w+) \{", r"struct \1_ {", text)
    text = text.replace("module msg {", "module msg { module dds_ {", 1)
    closing = text.rfind("  };\n};")
    if closing < 0:
        raise SystemExit("unexpected layout: no closing of module msg")
    return text[:closing] + "  }; };\n};" + text[closing + len("  };\n};"):]


def main():
    out_dir = pathlib.Path(sys.argv[1])
    for root in map(pathlib.Path, sys.argv[2:]):
        for idl in sorted(root.glob("*/msg/*.idl")):
            target = out_dir / idl.relative_to(root)
            target.parent.mkdir(parents=True, exist_ok=True)
            target.write_text(rewrite(idl.read_text()))


if __name__ == "__main__":
    main()
