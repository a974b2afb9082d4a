#!/usr/bin/env python3
"""The interface generator: bad .msg files fail with FILE:LINE, good ones generate."""

import os
import pathlib
import subprocess
import sys
import tempfile
import textwrap
import unittest

PACKAGE_DIR = pathlib.Path(__file__).resolve().parent.parent
SCRIPT = PACKAGE_DIR / 'scripts' / 'generate_interfaces.py'
FASTDDSGEN = os.environ.get('RTGNAV_FASTDDSGEN', 'fastddsgen')
CMAKE = os.environ.get('RTGNAV_TEST_CMAKE', 'cmake')


def write(path, text):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(textwrap.dedent(text).lstrip('\n'))
    return path


class GeneratorScriptTest(unittest.TestCase):

    def setUp(self):
        self.tmp = pathlib.Path(tempfile.mkdtemp(prefix='rtgnav_gen_test_'))
        self.dep_msg_dir = self.tmp / 'dep' / 'msg'
        write(self.dep_msg_dir / 'Point.msg', 'float64 x\nfloat64 y\nfloat64 z\n')

    def generate(self, *msg_files, extra=()):
        command = [sys.executable, str(SCRIPT), '--package', 'demo_msgs',
                   '--output-dir', str(self.tmp / 'out'), '--fastddsgen', FASTDDSGEN,
                   '--dependency', f'geometry_msgs={self.dep_msg_dir}', *extra,
                   *[str(f) for f in msg_files]]
        return subprocess.run(command, capture_output=True, text=True)

    def assert_fails_at(self, msg_file, line, *fragments):
        result = self.generate(msg_file)
        self.assertNotEqual(result.returncode, 0, result.stderr)
        self.assertIn(f'{msg_file}:{line}: error:', result.stderr)
        for fragment in fragments:
            self.assertIn(fragment, result.stderr)
        self.assertFalse((self.tmp / 'out').exists(), 'nothing may be written on error')

    def test_missing_field_name_names_file_and_line(self):
        bad = write(self.tmp / 'msg' / 'Broken.msg', '''
            # a comment line counts
            uint32 count
            string
            float64 ok
            ''')
        self.assert_fails_at(bad, 3, "'string'")

    def test_bad_default_value_names_line(self):
        bad = write(self.tmp / 'msg' / 'BadDefault.msg', 'int32 a\nint32 b not_a_number\n')
        self.assert_fails_at(bad, 2, 'not_a_number')

    def test_misspelled_primitive_names_line(self):
        bad = write(self.tmp / 'msg' / 'Typo.msg', 'float64 x\n\nfloat65 y\n')
        self.assert_fails_at(bad, 3, 'float65')

    def test_unknown_message_of_dependency(self):
        bad = write(self.tmp / 'msg' / 'UsesPointt.msg', '''
            string name
            geometry_msgs/Pointt where  # typo in the type
            ''')
        self.assert_fails_at(bad, 2, "unknown type 'geometry_msgs/Pointt'",
                             "'geometry_msgs' has no message 'Pointt'")

    def test_undeclared_dependency(self):
        bad = write(self.tmp / 'msg' / 'UsesNav.msg', 'nav_msgs/Odometry odom\n')
        self.assert_fails_at(bad, 1, "package 'nav_msgs' is not a dependency of demo_msgs")

    def test_unknown_own_message(self):
        bad = write(self.tmp / 'msg' / 'UsesOwn.msg', 'int8 a\nMissing m\n')
        self.assert_fails_at(bad, 2, "'demo_msgs' has no message 'Missing'")

    def test_good_messages_generate_guarded_idl_and_own_types_only(self):
        # Inner and Outer both use float64[4]: rosidl_adapter declares the same typedef in
        # both IDL files, which UsesPoint includes together.
        inner = write(self.tmp / 'msg' / 'Inner.msg',
                      'uint8 KIND_A = 1\nfloat32 value\nfloat64[4] quad\n')
        outer = write(self.tmp / 'msg' / 'Outer.msg', 'Inner inner\nInner[] more\nfloat64[4] q\n')
        point = write(self.tmp / 'dep_idl' / 'geometry_msgs' / 'msg' / 'Point.idl', '''
            module geometry_msgs { module msg { struct Point { double x; double y; double z; }; }; };
            ''')
        uses = write(self.tmp / 'msg' / 'UsesPoint.msg',
                     'geometry_msgs/Point p\nInner i\nOuter o\n')
        result = self.generate(inner, outer, uses,
                               extra=['--idl-include', str(point.parent.parent.parent)])
        self.assertEqual(result.returncode, 0, result.stderr + result.stdout)
        idl = (self.tmp / 'out' / 'idl' / 'demo_msgs' / 'msg' / 'Outer.idl').read_text()
        self.assertTrue(idl.startswith('#ifndef demo_msgs__msg__Outer__idl\n'))
        cpp = self.tmp / 'out' / 'cpp' / 'demo_msgs' / 'msg'
        self.assertEqual(sorted(p.name for p in cpp.iterdir()), sorted(
            [f'{n}{s}' for n in ('Inner', 'Outer', 'UsesPoint')
             for s in ('.h', '.cxx', 'PubSubTypes.h', 'PubSubTypes.cxx')] +
            ['inner.hpp', 'outer.hpp', 'uses_point.hpp']))
        traits = (cpp / 'uses_point.hpp').read_text()
        self.assertIn('#include "demo_msgs/msg/UsesPointPubSubTypes.h"', traits)
        self.assertIn('using PubSubType = demo_msgs::msg::UsesPointPubSubType;', traits)
        self.assertIn('setName("demo_msgs::msg::dds_::Outer_")',
                      (cpp / 'OuterPubSubTypes.cxx').read_text())
        self.assertIn('const uint8_t KIND_A = 1;', (cpp / 'Inner.h').read_text())


class CMakeBuildTest(unittest.TestCase):
    """A package with a bad .msg must fail `cmake --build`, naming the file and line."""

    def test_build_fails_naming_file_and_line(self):
        tmp = pathlib.Path(tempfile.mkdtemp(prefix='rtgnav_gen_build_'))
        source = tmp / 'bad_msgs'
        write(source / 'CMakeLists.txt', '''
            cmake_minimum_required(VERSION 3.16)
            project(bad_msgs CXX)
            find_package(rtgnav_interface_generator REQUIRED)
            rtgnav_generate_interfaces(MSGS msg/Good.msg msg/Bad.msg)
            ''')
        write(source / 'msg' / 'Good.msg', 'int32 a\n')
        write(source / 'msg' / 'Bad.msg', 'int32 a\nWhatever b\n')
        build = tmp / 'build'
        configure = subprocess.run(
            [CMAKE, '-S', str(source), '-B', str(build),
             f'-Drtgnav_interface_generator_DIR={PACKAGE_DIR / "cmake"}'],
            capture_output=True, text=True)
        self.assertEqual(configure.returncode, 0, configure.stdout + configure.stderr)
        result = subprocess.run([CMAKE, '--build', str(build)], capture_output=True, text=True)
        output = result.stdout + result.stderr
        self.assertNotEqual(result.returncode, 0, output)
        self.assertIn(f'{source / "msg" / "Bad.msg"}:2: error: unknown type '
                      "'bad_msgs/Whatever'", output)


if __name__ == '__main__':
    unittest.main(verbosity=2)
