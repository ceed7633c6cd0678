# SPDX-License-Identifier: Apache-2.0
"""lirs board: the core on a ULX3S board, over the board's USB serial port (rtl/boards/ulx3s; protocol in
lirs/board.py). Load the bitstream first: openFPGALoader -b ulx3s build/synth/ulx3s/ulx3s.bit.

    lirs board info --port /dev/ttyUSB0
    lirs board send IMAGE ... --port /dev/ttyUSB0 [--threshold N] [--polarity dark] [--check] [--json FILE]

`send` streams each image as one frame and prints its record; --check compares every record word with
the golden model (lirs.fixed.core.Core) fed the same frames.
"""

from .. import jsonio
from ..board import BAUD, BoardLink, SerialPort
from ..config import LirsConfig
from ..engines import record_object, registers, run_events
from ..errors import LirsError
from ..fixed.cases import frame_events
from ..fixed.params import Params
from ..fixed.post import unpack
from ..imagefile import read_gray

INFO_REGS = ("ID", "CONFIG", "FRAMES", "DROPPED", "STATUS")


def config(args):
    d = jsonio.load(args.config, "configuration") if args.config else {}
    if not isinstance(d, dict):
        raise LirsError("a configuration file must hold a JSON object")
    for key in ("threshold", "polarity"):
        if getattr(args, key) is not None:
            d[key] = getattr(args, key)
    try:
        return LirsConfig.from_dict(d)
    except TypeError as exc:
        raise LirsError(f"bad configuration: {exc}") from None


def info(args):
    with BoardLink(SerialPort(args.port, args.baud)) as link:
        link.sync()
        values = {name: link.read(name) for name in INFO_REGS}
    for name, v in values.items():
        print(f"{name:8s} 0x{v:08x}")
    if values["ID"] != 0x4C495253:
        raise LirsError("the board does not answer with the LIRS core's ID")
    return 0


def send(args):
    cfg = config(args)
    regs = registers(cfg)
    events = []
    for path in args.images:
        events += frame_events(read_gray(path), regs)
    with BoardLink(SerialPort(args.port, args.baud)) as link:
        link.sync()
        records = link.run(events)
    out, bad = [], 0
    if args.check:
        expected, _ = run_events("fixed", events, Params())
        bad = sum(a != b for a, b in zip(records, expected)) + abs(len(records) - len(expected))
    print("| image | flags | area | centroid (x, y) | axis | direction | rotation |")
    print("|---|---|---:|---|---:|---:|---:|")
    for path, words in zip(args.images, records):
        obj = record_object(unpack(words), (0, 0), regs["ALPHA"])
        out.append(dict(image=str(path), words=words, **{k: obj[k] for k in
                        ("status", "area", "centroid", "axis_deg", "direction_deg", "rotation_deg")}))
        fmt = (lambda v: "-" if v is None else f"{v:.4f}")
        cen = "-" if obj["centroid"] is None else f"{obj['centroid'][0]:.3f}, {obj['centroid'][1]:.3f}"
        print(f"| {path} | {','.join(obj['status']) or '-'} | {obj['area']} | {cen} | {fmt(obj['axis_deg'])} | "
              f"{fmt(obj['direction_deg'])} | {fmt(obj['rotation_deg'])} |")
    if args.json:
        jsonio.write(args.json, out)
    if args.check:
        print(f"{bad} record(s) differ from the golden model" if bad else
              f"all {len(records)} records match the golden model")
    return 1 if bad else 0


def register(sub):
    p = sub.add_parser("board", help="run frames through the core on a ULX3S board", description=__doc__)
    cmds = p.add_subparsers(dest="board_command", required=True)
    for name, fn, text in (("info", info, "read the core's status registers"),
                           ("send", send, "send images as frames and print their records")):
        c = cmds.add_parser(name, help=text)
        c.add_argument("--port", required=True, help="serial device, e.g. /dev/ttyUSB0")
        c.add_argument("--baud", type=int, default=BAUD, help=f"default {BAUD}, as the bitstream")
        c.set_defaults(func=fn)
        if name == "send":
            c.add_argument("images", nargs="+", metavar="IMAGE")
            c.add_argument("--config", metavar="JSON", help="LirsConfig settings file")
            c.add_argument("--threshold", type=int, metavar="N", help="gray threshold 0..255")
            c.add_argument("--polarity", choices=["bright", "dark"])
            c.add_argument("--check", action="store_true", help="compare the records with the golden model")
            c.add_argument("--json", metavar="FILE", help="write the records and angles as JSON")
