#!/usr/bin/env python3
"""Record an aircraft's telemetry into a Paparazzi flight log (.data).

    udp_data_logger.py OUT.data SECONDS [--sim-seconds S] [--port 4242] [--messages FILE]

Listens on the downlink UDP port (the telemetry of NPS, or of a real
ardrone2 over WiFi), decodes the PPRZ frames with pprzlink's own Python
library ($PAPARAZZI_HOME/sw/ext/pprzlink/lib/v2.0/python) and the messages
file the firmware was built with ($PAPARAZZI_HOME/var/messages.xml, which
holds the SMC messages after `make install`), and writes one line per
message as Paparazzi's server does in its .data files:

    <time> <ac_id> <MSG_NAME> <field> <field> ...   (arrays comma-separated)

time is seconds since the logger started. Stops after SECONDS of wall
time, or earlier, with --sim-seconds, once a message's "time" field (the
aircraft's own clock: SMC_NPS_TRUTH, SMC_ATTITUDE) reaches S, so a
simulator slower than its time factor still gets its whole flight logged.
Exit 1 when pprzlink or the messages file cannot be found, when no message
arrived, or when --sim-seconds was not reached.
"""
import argparse
import os
import sys
import threading
import time


def pprzlink_path():
    home = os.environ.get("PAPARAZZI_HOME", "")
    p = os.path.join(home, "sw", "ext", "pprzlink", "lib", "v2.0", "python", "src")
    if not home or not os.path.isdir(p):
        sys.exit("udp_data_logger: pprzlink's Python library not found under PAPARAZZI_HOME='%s' (%s)" % (home, p))
    return p


def fmt(v):
    if isinstance(v, (list, tuple)):
        return ",".join(fmt(x) for x in v)
    if isinstance(v, float):
        return "%.7g" % v
    return str(v)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("out")
    ap.add_argument("seconds", type=float)
    ap.add_argument("--sim-seconds", type=float, default=None)
    ap.add_argument("--port", type=int, default=4242)
    ap.add_argument("--messages", default=None)
    a = ap.parse_args()
    if not a.seconds > 0:
        sys.exit("udp_data_logger: SECONDS must be > 0, got %r" % a.seconds)
    sys.path.insert(0, pprzlink_path())
    from pprzlink import messages_xml_map
    from pprzlink.udp import UdpMessagesInterface
    msgs = a.messages or os.path.join(os.environ["PAPARAZZI_HOME"], "var", "messages.xml")
    if not os.path.isfile(msgs):
        sys.exit("udp_data_logger: messages file %s not found (build the firmware first)" % msgs)
    messages_xml_map.parse_messages(msgs)
    t0 = time.time()
    n = [0]
    sim = [0.0]
    done = threading.Event()
    out = open(a.out, "w")

    def on_msg(sender_id, address, msg, length, receiver_id=None, component_id=None):
        if done.is_set():
            return
        out.write("%.3f %d %s %s\n" % (time.time() - t0, sender_id, msg.name,
                                       " ".join(fmt(v) for v in msg.fieldvalues)))
        n[0] += 1
        if "time" in msg.fieldnames:
            sim[0] = max(sim[0], float(msg["time"]))
            if a.sim_seconds is not None and sim[0] >= a.sim_seconds:
                done.set()

    link = UdpMessagesInterface(on_msg, downlink_port=a.port, uplink_port=a.port + 1)
    link.server.settimeout(0.2)  # so the receiving thread sees the stop request
    link.start()
    try:
        done.wait(a.seconds)
    finally:
        link.running = False  # let the thread leave recvfrom before the socket closes
        link.join(2.0)
        link.stop()
        out.close()
    print("udp_data_logger: %d messages in %s, aircraft time %.1f s after %.1f s" %
          (n[0], a.out, sim[0], time.time() - t0), file=sys.stderr)
    if a.sim_seconds is not None and sim[0] < a.sim_seconds:
        print("udp_data_logger: aircraft time %.1f s < --sim-seconds %g after %g s" %
              (sim[0], a.sim_seconds, a.seconds), file=sys.stderr)
        return 1
    return 0 if n[0] > 0 else 1


if __name__ == "__main__":
    sys.exit(main())
