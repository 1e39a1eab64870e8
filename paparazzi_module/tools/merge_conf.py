#!/usr/bin/env python3
"""Merge example aircraft entries into a Paparazzi conf/conf.xml, keeping everything already there.

    merge_conf.py CONF.xml EXAMPLES.xml NAME [NAME ...]

Copies the <aircraft> entries named NAME from EXAMPLES.xml (e.g. paparazzi_module/conf/conf_gvf_dcf.xml)
to the end of CONF.xml (your conf/conf.xml; created with just those entries if it does not exist). The
rest of CONF.xml is left byte for byte as it was. An entry that is already there, identical, is
skipped; an entry whose name or AC_ID is already used by a different aircraft is refused (Paparazzi's
generators need both unique), and then nothing is written. Exit status: 0 merged (or nothing to do),
1 refused, 2 usage.
"""

import argparse
import os
import sys
import xml.etree.ElementTree as ET


class MergeError(Exception):
    pass


def aircraft_entries(path):
    """The <aircraft> elements of a conf file, by name."""
    try:
        root = ET.parse(path).getroot()
    except (ET.ParseError, OSError) as e:
        raise MergeError("%s: %s" % (path, e))
    if root.tag != "conf":
        raise MergeError("%s: the root element is <%s>, not <conf>" % (path, root.tag))
    return [a for a in root.findall("aircraft")]


def entry_text(aircraft):
    """One aircraft entry as conf.xml writes it: an attribute a line."""
    attrs = "".join('\n   %s="%s"' % (k, v.replace("&", "&amp;").replace('"', "&quot;"))
                    for k, v in aircraft.attrib.items())
    return "  <aircraft%s\n  />\n" % attrs


def merge(conf_path, examples_path, names):
    examples = {a.get("name"): a for a in aircraft_entries(examples_path)}
    missing = [n for n in names if n not in examples]
    if missing:
        raise MergeError("%s has no aircraft %s (it has: %s)"
                         % (examples_path, ", ".join(missing), ", ".join(sorted(examples))))
    existing = aircraft_entries(conf_path) if os.path.exists(conf_path) else []
    by_name = {a.get("name"): a for a in existing}
    by_id = {a.get("ac_id"): a for a in existing}
    added, skipped, refusals = [], [], []
    for name in names:
        new = examples[name]
        old = by_name.get(name)
        if old is not None:
            if old.attrib == new.attrib:
                skipped.append(name)
            else:
                refusals.append("%s is already in %s with other values (AC_ID %s): rename one of them"
                                % (name, conf_path, old.get("ac_id")))
            continue
        clash = by_id.get(new.get("ac_id"))
        if clash is not None:
            refusals.append("AC_ID %s of %s is already %s's in %s: change one of them (AC_IDs must be unique)"
                            % (new.get("ac_id"), name, clash.get("name"), conf_path))
            continue
        added.append(new)
        by_name[name] = new
        by_id[new.get("ac_id")] = new
    if refusals:
        raise MergeError("; ".join(refusals))
    if added:
        block = "".join(entry_text(a) for a in added)
        if os.path.exists(conf_path):
            with open(conf_path) as f:
                text = f.read()
            end = text.rfind("</conf>")
            if end < 0:
                raise MergeError("%s has no </conf>" % conf_path)
            text = text[:end] + block + text[end:]
        else:
            text = "<conf>\n" + block + "</conf>\n"
        with open(conf_path, "w") as f:
            f.write(text)
    return added, skipped


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("conf", help="your conf/conf.xml (created if it does not exist)")
    p.add_argument("examples", help="the file with the entries to copy, e.g. paparazzi_module/conf/conf_gvf_dcf.xml")
    p.add_argument("names", nargs="+", help="aircraft names to copy, e.g. DCF_NPS_21 DCF_NPS_22 DCF_NPS_23")
    args = p.parse_args(argv)
    try:
        added, skipped = merge(args.conf, args.examples, args.names)
    except MergeError as e:
        print("merge_conf: refused, nothing written: %s" % e, file=sys.stderr)
        return 1
    for a in added:
        print("merge_conf: added %s (AC_ID %s) to %s" % (a.get("name"), a.get("ac_id"), args.conf))
    for n in skipped:
        print("merge_conf: %s is already in %s" % (n, args.conf))
    return 0


if __name__ == "__main__":
    sys.exit(main())
