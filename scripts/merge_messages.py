#!/usr/bin/env python3
"""Merge the SMC modules' telemetry messages into a Paparazzi messages.xml.

    merge_messages.py SMC_MESSAGES_XML BASE_MESSAGES_XML OUT_XML

BASE is pprzlink's messages.xml (or an existing custom conf/messages.xml);
the messages of SMC_MESSAGES_XML replace any of the same name in the class
named by its root's "class" attribute and are appended otherwise. An id
already used by another message of that class is refused (exit 2, nothing
written). Idempotent: merging twice gives the same file.
"""
import os
import sys
import xml.etree.ElementTree as ET


def fail(msg):
    print("merge_messages: " + msg, file=sys.stderr)
    sys.exit(2)


def main(argv):
    if len(argv) != 4:
        fail("usage: merge_messages.py SMC_MESSAGES_XML BASE_MESSAGES_XML OUT_XML")
    smc_path, base_path, out_path = argv[1:]
    try:
        smc = ET.parse(smc_path).getroot()
        text = open(base_path, encoding="utf-8").read()
        base = ET.fromstring(text)
    except (OSError, ET.ParseError) as e:
        fail(str(e))
    cls_name = smc.get("class")
    cls = next((c for c in base.findall("msg_class") if c.get("name") == cls_name), None)
    if cls is None:
        fail("%s: class '%s' (from %s) not found" % (base_path, cls_name, smc_path))
    new = smc.findall("message")
    names = {m.get("name") for m in new}
    for m in list(cls.findall("message")):
        if m.get("name") in names:
            cls.remove(m)
    used = {m.get("id"): m.get("name") for m in cls.findall("message")}
    for m in new:
        if m.get("id") in used:
            fail("%s: id %s of %s is already %s in class %s of %s"
                 % (smc_path, m.get("id"), m.get("name"), used[m.get("id")], cls_name, base_path))
        m.tail = "\n\n    "
        cls.append(m)
    head = text[:text.find("<protocol")]  # keep the XML declaration and DOCTYPE
    body = ET.tostring(base, encoding="unicode")
    merged = head + body + "\n"
    try:
        with open(out_path, encoding="utf-8") as f:
            if f.read() == merged:
                return  # unchanged: keep its date (no needless header regeneration)
    except OSError:
        pass
    with open(out_path + ".tmp", "w", encoding="utf-8") as f:
        f.write(merged)
    os.replace(out_path + ".tmp", out_path)
    print("merge_messages: %d messages (%s) into %s" % (len(new), ", ".join(sorted(names)), out_path))


if __name__ == "__main__":
    main(sys.argv)
