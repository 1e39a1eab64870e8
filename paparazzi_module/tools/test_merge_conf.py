#!/usr/bin/env python3
"""Tests of merge_conf.py: entries are added, the rest of the file is kept, clashes are refused."""

import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import merge_conf  # noqa: E402

EXAMPLES = """<conf>
  <!-- examples -->
  <aircraft name="A21" ac_id="21" airframe="airframes/a.xml" flight_plan="fp.xml"/>
  <aircraft name="A22" ac_id="22" airframe="airframes/a.xml" flight_plan="fp.xml"/>
</conf>
"""

USER = """<conf>
  <!-- the user's own aircraft: kept byte for byte -->
  <aircraft name="Mine" ac_id="5" airframe="airframes/mine.xml" flight_plan="mine.xml"/>
</conf>
"""


class MergeTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp()
        self.examples = os.path.join(self.dir, "examples.xml")
        self.conf = os.path.join(self.dir, "conf.xml")
        with open(self.examples, "w") as f:
            f.write(EXAMPLES)

    def write_conf(self, text):
        with open(self.conf, "w") as f:
            f.write(text)

    def read_conf(self):
        with open(self.conf) as f:
            return f.read()

    def test_given_a_users_conf_when_merged_then_it_keeps_their_aircraft_and_gains_the_examples(self):
        self.write_conf(USER)
        self.assertEqual(merge_conf.main([self.conf, self.examples, "A21", "A22"]), 0)
        text = self.read_conf()
        self.assertTrue(text.startswith(USER[: USER.rindex("</conf>")]), text)
        names = [a.get("name") for a in merge_conf.aircraft_entries(self.conf)]
        self.assertEqual(names, ["Mine", "A21", "A22"])

    def test_merging_twice_adds_nothing(self):
        self.write_conf(USER)
        merge_conf.main([self.conf, self.examples, "A21"])
        once = self.read_conf()
        self.assertEqual(merge_conf.main([self.conf, self.examples, "A21"]), 0)
        self.assertEqual(self.read_conf(), once)

    def test_a_taken_ac_id_is_refused_and_nothing_is_written(self):
        self.write_conf(USER.replace('ac_id="5"', 'ac_id="22"'))
        before = self.read_conf()
        self.assertEqual(merge_conf.main([self.conf, self.examples, "A21", "A22"]), 1)
        self.assertEqual(self.read_conf(), before)

    def test_a_taken_name_with_other_values_is_refused(self):
        self.write_conf(USER.replace('name="Mine"', 'name="A21"'))
        self.assertEqual(merge_conf.main([self.conf, self.examples, "A21"]), 1)

    def test_an_unknown_example_is_refused(self):
        self.write_conf(USER)
        self.assertEqual(merge_conf.main([self.conf, self.examples, "A99"]), 1)

    def test_without_a_conf_one_is_created(self):
        self.assertEqual(merge_conf.main([self.conf, self.examples, "A22"]), 0)
        self.assertEqual([a.get("ac_id") for a in merge_conf.aircraft_entries(self.conf)], ["22"])


if __name__ == "__main__":
    unittest.main()
