#!/usr/bin/env python3
"""Captures the RTPS datagrams on the loopback interface (root: an AF_PACKET socket) until
SIGTERM or --seconds, and prints what was readable on the wire as JSON:

  messages        RTPS messages seen (UDP payloads starting with "RTPS")
  discovery       of them, the participant announcements and authentication handshakes
                  (SPDP and the stateless message writer), which DDS Security leaves clear
  whole           of the others, those whose first submessage is SRTPS_PREFIX (0x33): the
                  whole message encrypted (governance rtps_protection_kind ENCRYPT)
  submessage      of the others, those whose every submessage is secured one by one
                  (SEC_PREFIX, SEC_BODY, SEC_POSTFIX) but for INFO_DST, INFO_TS and padding: the
                  key exchange's volatile channel, which DDS Security never wraps whole
  clear           the rest, with the 10 commonest submessage sequences (hex ids) in
                  clear_kinds
  with_strings    of the others, those containing any of --strings in clear (e.g. a topic or
                  type name), with the strings found

Usage: rtps_sniff.py --out FILE --domain D [--seconds S] [--strings a,b,...] [--ready FILE]
"""
import argparse
import json
import signal
import socket
import struct
import sys
import time

ETH_P_ALL = 0x0003
SRTPS_PREFIX = 0x33
SEC_SUBMESSAGES = {0x30, 0x31, 0x32}  # SEC_BODY, SEC_PREFIX, SEC_POSTFIX
HEADER_SUBMESSAGES = {0x09, 0x0E}     # INFO_TS, INFO_DST
VENDOR = 0x80  # vendor-specific ids from here: Fast DDS appends one (56 bytes of GUIDs and
               # sequence numbers, no user data), also to its SPDP announcements
DATA = 0x15
# Writers whose messages DDS Security sends unprotected: SPDP, the participant stateless
# message writer (the authentication handshake).
CLEAR_WRITERS = {0x000100C2, 0x000201C3}


def rtps_payload(frame, ports=None):
    """The UDP payload of an Ethernet/IPv4 frame on lo (to a port in `ports`), or None."""
    if len(frame) < 14 + 20 + 8 or frame[12:14] != b"\x08\x00":
        return None
    ip = frame[14:]
    ihl = (ip[0] & 0x0F) * 4
    if ip[9] != 17:  # UDP
        return None
    (dport,) = struct.unpack(">H", ip[ihl + 2:ihl + 4])
    if ports is not None and dport not in ports:
        return None
    return ip[ihl + 8:]


def submessages(msg):
    """(id, flags, body) of each submessage of an RTPS message (after its 20-byte header)."""
    pos = 20
    while pos + 4 <= len(msg):
        sid, flags = msg[pos], msg[pos + 1]
        (length,) = struct.unpack("<H" if flags & 1 else ">H", msg[pos + 2:pos + 4])
        body = msg[pos + 4:pos + 4 + length] if length else msg[pos + 4:]
        yield sid, flags, body
        if length == 0:
            break
        pos += 4 + length


def is_clear_by_design(msg):
    for sid, flags, body in submessages(msg):
        if sid == DATA and len(body) >= 12:
            (writer,) = struct.unpack(">I", body[8:12])
            if writer in CLEAR_WRITERS:
                return True
    return False


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", required=True, help="JSON file written at the end")
    ap.add_argument("--seconds", type=float, default=600.0, help="stop after this long")
    ap.add_argument("--domain", type=int, required=True,
                    help="DDS domain id: only datagrams to its ports (7400 + 250 * domain, 250 ports)")
    ap.add_argument("--strings", default="", help="comma-separated strings to look for")
    ap.add_argument("--ready", help="file created once the capture is running")
    a = ap.parse_args()
    wanted = [s.encode() for s in a.strings.split(",") if s]
    ports = range(7400 + 250 * a.domain, 7400 + 250 * (a.domain + 1))
    try:
        sock = socket.socket(socket.AF_PACKET, socket.SOCK_RAW, socket.htons(ETH_P_ALL))
        sock.bind(("lo", 0))
    except PermissionError:
        sys.exit("rtps_sniff.py: needs root (an AF_PACKET socket on lo)")
    sock.settimeout(0.2)
    stop = []
    signal.signal(signal.SIGTERM, lambda *_: stop.append(1))
    if a.ready:
        open(a.ready, "w").close()
    stats = {"messages": 0, "discovery": 0, "whole": 0, "submessage": 0, "clear": 0,
             "with_strings": 0, "strings_found": []}
    found = set()
    clear_kinds = {}
    end = time.monotonic() + a.seconds
    while not stop and time.monotonic() < end:
        try:
            frame, addr = sock.recvfrom(65535)
        except socket.timeout:
            continue
        if addr[2] == socket.PACKET_OUTGOING:  # each datagram on lo is seen twice
            continue
        msg = rtps_payload(frame, ports)
        if msg is None or msg[:4] != b"RTPS":
            continue
        stats["messages"] += 1
        if is_clear_by_design(msg):
            stats["discovery"] += 1
            continue
        first = next(submessages(msg), None)
        ids = [sid for sid, _, _ in submessages(msg)]
        if ids and ids[0] == SRTPS_PREFIX:
            stats["whole"] += 1
        elif SEC_SUBMESSAGES & set(ids) and all(
                i in SEC_SUBMESSAGES or i in HEADER_SUBMESSAGES or i >= VENDOR for i in ids):
            stats["submessage"] += 1
        else:
            stats["clear"] += 1
            kinds = "+".join("%02x" % i for i in ids)
            clear_kinds[kinds] = clear_kinds.get(kinds, 0) + 1
        hits = [w for w in wanted if w in msg]
        if hits:
            stats["with_strings"] += 1
            found.update(h.decode() for h in hits)
    stats["strings_found"] = sorted(found)
    stats["clear_kinds"] = dict(sorted(clear_kinds.items(), key=lambda kv: -kv[1])[:10])
    with open(a.out, "w") as f:
        json.dump(stats, f)


if __name__ == "__main__":
    main()
