# SPDX-License-Identifier: Apache-2.0
"""Host side of the ULX3S board link (rtl/boards/ulx3s/uart_link.v): the byte protocol, the schedule that
keeps the board from stalling, and a serial port opened with the standard library (no pyserial).

Protocol, 8N1 at 3 Mbaud by default, multi-byte values little-endian:
    host -> board   'W' ADDR D0..D3        register write        'R' ADDR     register read
                    'F' W0 W1 H0 H1 PIXELS  one W x H frame       'X'          reset the core
    board -> host   'V' D0..D3              read reply            'D' + 36 words of 4 bytes: a record
A frame's start of frame and ends of line follow from its header. A command left incomplete for 0.1 s is
abandoned, so a pause resynchronises the link.

Everything but `SerialPort` works on bytes, so the encoder, the decoder and the schedule run against the
simulated board (sim/test_ulx3s_top.py) exactly as against the real one.

    with BoardLink(SerialPort("/dev/ttyUSB0")) as link:
        link.sync()                                  # pause, drop stale input, reset the core
        words = link.run(frame_events(image, {"THRESHOLD": 100}))
"""

import os
import time

import numpy as np

from .errors import LirsError
from .fixed.core import Core
from .fixed.layout import RECORD_WORDS, REGS

BAUD = 3_000_000
RESYNC_S = 0.15          # longer than the link's 0.1 s command timeout
RECORD, VALUE = b"D", b"V"


def _reg(name):
    if name not in REGS:
        raise LirsError(f"no register {name!r}")
    return REGS[name][0]


def encode_write(name, value):
    return b"W" + bytes([_reg(name)]) + (int(value) & 0xFFFFFFFF).to_bytes(4, "little")


def encode_read(name):
    return b"R" + bytes([_reg(name)])


def encode_reset():
    return b"X"


def frame_shape(tdata, tuser, tlast):
    """(W, H) of beats that form exactly one frame as the board sends it (SOF first, EOL every W-th)."""
    n = len(tdata)
    ends = np.flatnonzero(tlast)
    w = int(ends[0]) + 1 if len(ends) else 0
    if not n or not w or n % w or n // w > 0xFFFF or w > 0xFFFF:
        raise LirsError("the board link sends whole frames only (one SOF, W x H beats, W, H <= 65535)")
    sof = np.zeros(n, bool)
    sof[0] = True
    eol = (np.arange(n) % w) == w - 1
    if not (np.array_equal(np.asarray(tuser, bool), sof) and np.array_equal(np.asarray(tlast, bool), eol)):
        raise LirsError("the board link sends whole frames only (one SOF, an EOL at every W-th beat)")
    return w, n // w


def encode_frame(tdata, tuser, tlast):
    w, h = frame_shape(tdata, tuser, tlast)
    return b"F" + w.to_bytes(2, "little") + h.to_bytes(2, "little") + np.asarray(tdata, np.uint8).tobytes()


class Decoder:
    """Board-to-host bytes -> messages ("record", [36 words]) and ("value", int)."""

    def __init__(self):
        self.buf = bytearray()

    def feed(self, data):
        self.buf += data
        out = []
        while self.buf:
            tag = self.buf[:1]
            size = {RECORD: 4 * RECORD_WORDS, VALUE: 4}.get(bytes(tag))
            if size is None:
                raise LirsError(f"the board sent an unknown message byte 0x{self.buf[0]:02x}")
            if len(self.buf) < 1 + size:
                break
            body, self.buf = bytes(self.buf[1:1 + size]), self.buf[1 + size:]
            words = [int.from_bytes(body[i:i + 4], "little") for i in range(0, size, 4)]
            out.append(("record", words) if tag == RECORD else ("value", words[0]))
        return out


def schedule(events, params=None):
    """[(bytes, need)]: send bytes once `need` records have come back, so that the board never stalls.

    Frame k goes out once every record of frames 0 .. k-2 has arrived (two frames in flight, the core's
    two line-table banks): the golden model's records, by their frame id, a frame's records in a row
    (one per part). A reset waits for every record. Returns the steps and the total record count.
    """
    core, steps, pending, total = Core(params), [], b"", 0
    frames, before, seen = 0, 0, []       # since the last reset: frames sent, then each record's frame
    for ev in events:
        if ev[0] == "write":
            pending += encode_write(ev[1], ev[2])
            core.write(ev[1], ev[2])
        elif ev[0] == "reset":
            steps.append((pending + encode_reset(), total))
            pending, frames, before, seen = b"", 0, total, []
            core.reset()
        else:
            need = before + sum(1 for f in seen if f <= frames - 2)
            steps.append((pending + encode_frame(*ev[1:]), need))
            pending = b""
            for rec in core.feed(*ev[1:]):
                last = seen[-1] if seen else 0
                seen.append(last + ((rec.fields["frame_id"] - last) & 0xFFFF))    # the id wraps at 2^16
            total = before + len(seen)
            frames += 1
    if pending:
        steps.append((pending, 0))
    return steps, total


class BoardLink:
    """The protocol over a port object with read(n) -> bytes (b"" on timeout) and write(bytes)."""

    def __init__(self, port, timeout_s=5.0):
        self.port, self.timeout_s = port, timeout_s
        self.decoder, self.records, self.values = Decoder(), [], []

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        close = getattr(self.port, "close", None)
        if close:
            close()

    def _poll(self):
        data = self.port.read(4096)
        for kind, v in self.decoder.feed(data):
            (self.records if kind == "record" else self.values).append(v)
        return bool(data)

    def _wait(self, done, what):
        deadline = time.monotonic() + self.timeout_s
        while not done():
            if self._poll():
                deadline = time.monotonic() + self.timeout_s
            elif time.monotonic() > deadline:
                raise LirsError(f"no answer from the board while waiting for {what}")

    def sync(self):
        """Let any half-sent command time out, drop stale input, reset the core."""
        time.sleep(RESYNC_S)
        while self.port.read(4096):
            pass
        self.decoder, self.records, self.values = Decoder(), [], []
        self.port.write(encode_reset())

    def read(self, name):
        self.port.write(encode_read(name))
        n = len(self.values)
        self._wait(lambda: len(self.values) > n, f"register {name}")
        return self.values.pop()

    def run(self, events, params=None):
        """Record words of every frame the events close, in order."""
        steps, total = schedule(events, params)
        start = len(self.records)
        for data, need in steps:
            self._wait(lambda: len(self.records) - start >= need, f"record {need - 1}")
            self.port.write(data)
        self._wait(lambda: len(self.records) - start >= total, f"record {total - 1}")
        return self.records[start:start + total]


class SerialPort:
    """A tty in raw 8N1 mode at `baud`, reads returning after at most 0.1 s (termios, POSIX only)."""

    def __init__(self, path, baud=BAUD):
        import termios
        import tty
        speed = getattr(termios, f"B{baud}", None)
        if speed is None:
            raise LirsError(f"baud rate {baud} is not supported by this system's termios")
        try:
            self.fd = os.open(path, os.O_RDWR | os.O_NOCTTY)
        except OSError as exc:
            raise LirsError(f"cannot open {path}: {exc.strerror}") from None
        try:
            tty.setraw(self.fd)
            attrs = termios.tcgetattr(self.fd)
            attrs[2] = (attrs[2] & ~(termios.PARENB | termios.CSTOPB | termios.CRTSCTS)) | termios.CLOCAL
            attrs[4] = attrs[5] = speed
            attrs[6][termios.VMIN], attrs[6][termios.VTIME] = 0, 1
            termios.tcsetattr(self.fd, termios.TCSANOW, attrs)
        except termios.error as exc:
            os.close(self.fd)
            raise LirsError(f"{path} is not a serial port ({exc.args[-1]})") from None

    def read(self, n):
        return os.read(self.fd, n)

    def write(self, data):
        view = memoryview(data)
        while view:
            view = view[os.write(self.fd, view):]

    def close(self):
        os.close(self.fd)
