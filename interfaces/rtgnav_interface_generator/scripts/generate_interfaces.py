#!/usr/bin/env python3
"""Generates Fast DDS C++ types from ROS 2 .msg files.

  .msg --(rosidl_adapter)--> .idl (wrapped in an include guard) --(fastddsgen -typeros2 -cs)--> C++

The .msg files are the source of truth. Every message is checked before anything is
written: a syntax error or a field type that is neither primitive, nor a message of
this package, nor a message of a declared dependency fails with `FILE:LINE: error: ...`.

Outputs, under --output-dir:
  idl/<pkg>/msg/<Name>.idl
  cpp/<pkg>/msg/<Name>.h, <Name>.cxx, <Name>PubSubTypes.h, <Name>PubSubTypes.cxx  (fastddsgen)
  cpp/<pkg>/msg/<name>.hpp   the header C++ code includes, named as in ROS 2
                             ("std_msgs/msg/string.hpp"), with the type's traits
Files whose content did not change are not rewritten, so nothing downstream rebuilds.
"""

import argparse
import contextlib
import io
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile

from rosidl_adapter.parser import InvalidFieldDefinition, parse_message_string
from rosidl_adapter.resource import expand_template
from rosidl_pycommon import convert_camel_case_to_lower_case_underscore

GENERATED_SUFFIXES = ('.h', '.cxx', 'PubSubTypes.h', 'PubSubTypes.cxx')
ANSI_ESCAPE = re.compile(r'\x1b\[[0-9;]*m')
ARRAY_TYPEDEF = re.compile(rb'^(\s*)typedef \S+ (\w+)\[\d+\];$', re.MULTILINE)


class MsgError(Exception):
    """An error located at a line of a .msg file."""

    def __init__(self, path, line_number, message):
        super().__init__(f'{path}:{line_number}: error: {message}')


def parse_quietly(package, name, text):
    """rosidl_adapter prints its own half-messages to stderr; we report our own."""
    with contextlib.redirect_stderr(io.StringIO()):
        return parse_message_string(package, name, text)


def parse_msg(path, package):
    text = path.read_text(encoding='utf-8')
    try:
        return parse_quietly(package, path.stem, text), text
    except Exception as whole_file_error:  # rosidl_adapter raises many exception types
        # The parser does not say where it failed: find the first prefix that fails.
        lines = text.splitlines()
        for line_count in range(1, len(lines) + 1):
            try:
                parse_quietly(package, path.stem, '\n'.join(lines[:line_count]))
            except Exception as line_error:
                reason = 'expected a field (TYPE NAME [DEFAULT]) or a constant ' \
                    '(TYPE NAME=VALUE)' if isinstance(line_error, InvalidFieldDefinition) \
                    else str(line_error) or type(line_error).__name__
                raise MsgError(path, line_count,
                               f"{reason}, in '{lines[line_count - 1].strip()}'") from None
        raise MsgError(path, len(lines), str(whole_file_error)) from None


def field_line_number(text, field_name):
    pattern = re.compile(r'^\s*\S+\s+' + re.escape(field_name) + r'(\s|$|#)')
    for number, line in enumerate(text.splitlines(), start=1):
        if pattern.match(line.split('#', 1)[0] + ' '):
            return number
    return 1


def check_field_types(path, spec, text, package, own_messages, dependency_messages):
    for field in spec.fields:
        field_type = field.type
        if field_type.is_primitive_type():
            continue
        known = own_messages if field_type.pkg_name == package else \
            dependency_messages.get(field_type.pkg_name)
        if known is None:
            reason = (f"package '{field_type.pkg_name}' is not a dependency of {package} "
                      f"(dependencies: {', '.join(sorted(dependency_messages)) or 'none'})")
        elif field_type.type not in known:
            reason = f"'{field_type.pkg_name}' has no message '{field_type.type}'"
        else:
            continue
        raise MsgError(path, field_line_number(text, field.name),
                       f"unknown type '{field_type.pkg_name}/{field_type.type}' of field "
                       f"'{field.name}': {reason}")


def write_if_changed(path, content):
    path.parent.mkdir(parents=True, exist_ok=True)
    if path.exists() and path.read_bytes() == content:
        return
    path.write_bytes(content)


def guard_array_typedefs(body, package):
    """rosidl_adapter declares e.g. `typedef double double__36[36];` in every file that
    uses a double[36]; two such files in one module are a redefinition to fastddsgen."""
    def guarded(match):
        macro = package.encode() + b'__msg__' + match.group(2) + b'__typedef'
        return b'#ifndef ' + macro + b'\n#define ' + macro + b'\n' + match.group(0) + b'\n#endif'
    return ARRAY_TYPEDEF.sub(guarded, body)


def to_idl(spec, package, msg_path):
    """rosidl_adapter's IDL, with include guards: fastddsgen fails on a double include."""
    with tempfile.TemporaryDirectory() as scratch:
        out = pathlib.Path(scratch) / 'out.idl'
        expand_template('msg.idl.em', {
            'pkg_name': package,
            'relative_input_file': f'msg/{msg_path.name}',
            'msg': spec,
        }, out, encoding='iso-8859-1')
        body = guard_array_typedefs(out.read_bytes(), package)
    guard = f'{package}__msg__{spec.msg_name}__idl'.encode()
    return b'#ifndef ' + guard + b'\n#define ' + guard + b'\n' + body + b'\n#endif\n'


def type_support_header(package, name):
    """`#include "<pkg>/msg/<name>.hpp"` as in ROS 2; rtgnav::MessageTypeSupport<T> ties
    the message class to its Fast DDS type support without naming either in user code."""
    guard = f'{package}__msg__{convert_camel_case_to_lower_case_underscore(name)}__hpp'.upper()
    return f"""// generated by rtgnav_interface_generator from {package}/msg/{name}.msg
#ifndef {guard}
#define {guard}

#include "{package}/msg/{name}.h"
#include "{package}/msg/{name}PubSubTypes.h"

namespace rtgnav {{
template <typename Message> struct MessageTypeSupport;

template <> struct MessageTypeSupport<{package}::msg::{name}> {{
  using PubSubType = {package}::msg::{name}PubSubType;
  static constexpr const char* ros_type_name() {{ return "{package}/msg/{name}"; }}
  static constexpr const char* dds_type_name() {{ return "{package}::msg::dds_::{name}_"; }}
}};
}}  // namespace rtgnav

#endif  // {guard}
""".encode()


def type_support_header_name(name):
    return convert_camel_case_to_lower_case_underscore(name) + '.hpp'


def run_fastddsgen(fastddsgen, idl_files, include_dirs, work_dir):
    # fastddsgen preprocesses every IDL into its temporary directory under the IDL's own
    # name (default /tmp): two packages generating at once that both include, say,
    # builtin_interfaces/msg/Time.idl would read each other's half-written copy. A private
    # temporary directory per run keeps parallel builds apart.
    temp_dir = pathlib.Path(work_dir) / 'fastddsgen_tmp'
    temp_dir.mkdir()
    command = [fastddsgen, '-typeros2', '-cs', '-replace', '-d', str(work_dir), '-t', str(temp_dir)]
    for include_dir in include_dirs:
        command += ['-I', str(include_dir)]
    command += [str(f) for f in idl_files]
    result = subprocess.run(command, capture_output=True, text=True)
    output = ANSI_ESCAPE.sub('', result.stdout + result.stderr)
    if result.returncode != 0 or re.search(r'\berror\b', output, re.IGNORECASE):
        sys.exit(f'fastddsgen failed ({" ".join(command)}):\n{output}')


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--package', required=True)
    parser.add_argument('--output-dir', required=True, type=pathlib.Path)
    parser.add_argument('--dependency', action='append', default=[], metavar='PKG=MSG_DIR',
                        help='a dependency and the folder of its .msg files')
    parser.add_argument('--idl-include', action='append', default=[], type=pathlib.Path,
                        help="a folder holding <pkg>/msg/*.idl of a dependency")
    parser.add_argument('--fastddsgen', default='fastddsgen')
    parser.add_argument('--check-only', action='store_true',
                        help='validate the .msg files and write nothing')
    parser.add_argument('--print-header-names', action='store_true',
                        help='print the <name>.hpp header of each message and exit')
    parser.add_argument('msg_files', nargs='+', type=pathlib.Path)
    args = parser.parse_args()

    dependency_messages = {}
    for item in args.dependency:
        name, _, msg_dir = item.partition('=')
        dependency_messages[name] = {p.stem for p in pathlib.Path(msg_dir).glob('*.msg')}
    own_messages = {p.stem for p in args.msg_files}
    if args.print_header_names:
        print(';'.join(type_support_header_name(p.stem) for p in args.msg_files))
        return

    specs = []
    errors = []
    for msg_path in args.msg_files:
        try:
            if msg_path.suffix != '.msg':
                raise MsgError(msg_path, 1, 'not a .msg file')
            if not msg_path.is_file():
                raise MsgError(msg_path, 1, 'no such file')
            spec, text = parse_msg(msg_path, args.package)
            check_field_types(msg_path, spec, text, args.package, own_messages,
                              dependency_messages)
            specs.append((msg_path, spec))
        except MsgError as error:
            errors.append(str(error))
    if errors:
        sys.exit('\n'.join(errors))
    if args.check_only:
        return

    idl_root = args.output_dir / 'idl'
    idl_files = []
    for msg_path, spec in specs:
        idl_path = idl_root / args.package / 'msg' / f'{spec.msg_name}.idl'
        write_if_changed(idl_path, to_idl(spec, args.package, msg_path))
        idl_files.append(idl_path)

    cpp_dir = args.output_dir / 'cpp' / args.package / 'msg'
    with tempfile.TemporaryDirectory() as work_dir:
        run_fastddsgen(args.fastddsgen, idl_files, [idl_root] + args.idl_include,
                       pathlib.Path(work_dir))
        # fastddsgen also writes every included type: keep only this package's own.
        for _, spec in specs:
            for suffix in GENERATED_SUFFIXES:
                name = spec.msg_name + suffix
                write_if_changed(cpp_dir / name, (pathlib.Path(work_dir) / name).read_bytes())
            write_if_changed(cpp_dir / type_support_header_name(spec.msg_name),
                             type_support_header(args.package, spec.msg_name))


if __name__ == '__main__':
    main()
