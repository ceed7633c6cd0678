# SPDX-License-Identifier: Apache-2.0
"""ulx3s_top, the ULX3S board top, with its PLL replaced by sim/tb_ulx3s_pll.v: register writes, reads
and frames go in on the UART receive pin as lirs.board encodes them (on lirs.board's schedule), and the
records decoded from the UART transmit pin must equal the golden model's (lirs.fixed.core.Core) for the
same events. Also: an abandoned frame after the link's timeout, the error LED, the reset button."""


import cocotb
import numpy as np
from cocotb.clock import Clock
from cocotb.triggers import FallingEdge, Timer, with_timeout

import simlib
from lirs.board import Decoder, encode_frame, encode_read, encode_reset, encode_write, frame_shape, schedule
from lirs.engines import run_events
from lirs.fixed.cases import frame_events, random_frames
from lirs.fixed.core import frame_beats
from lirs.fixed.layout import RECORD_WORDS, REGS
from lirs.fixed.params import Params
from lirs import synth
from stream_tb import make_rng
from test_lirs_regs import config_word
from test_post_frame import latency_bound

CORE = [str(simlib.REPO / s) for s in synth.CORE_SOURCES]
BOARD = ["boards/ulx3s/ulx3s_top.v", "boards/ulx3s/uart_link.v", "boards/ulx3s/uart_rx.v",
         "boards/ulx3s/uart_tx.v", "../sim/tb_ulx3s_pll.v"]
CLK_MULT, BAUD = 3, 3_000_000                              # the bitstream's (python -m lirs.synth --bitstream)
TIMEOUT_MS = 1                                             # the bitstream has 100; 1 keeps the wait short
CLK_NS = 10
BIT_NS = round(25e6 * CLK_MULT / BAUD) * CLK_NS           # ulx3s_top's clocks per bit, at the model's clock
TIMEOUT_CLOCKS = 25_000 * CLK_MULT * TIMEOUT_MS            # uart_link's TIMEOUT in ulx3s_top
ID = REGS["ID"][2]
RECORD_BYTES = 1 + 4 * RECORD_WORDS


def line_ns(n_bytes):
    """Time n bytes take on the line (start, eight data and stop bits each)."""
    return n_bytes * 10 * BIT_NS


def latency_ns(shapes):
    """The post-frame stage's latency bound (at the core's default parameters) summed over frames of
    the given (height, width)."""
    return sum(latency_bound(Params(), h, w) for h, w in shapes) * CLK_NS


class Host:
    """The host end of the FTDI link: bytes out on ftdi_txd, messages decoded from ftdi_rxd."""

    def __init__(self, dut):
        self.dut, self.decoder, self.records, self.values = dut, Decoder(), [], []
        cocotb.start_soon(self._receive())

    async def send(self, data):
        for byte in data:
            for level in [0] + [byte >> i & 1 for i in range(8)] + [1]:
                self.dut.ftdi_txd.value = level
                await Timer(BIT_NS, unit="ns")

    async def _receive(self):
        line = self.dut.ftdi_rxd
        while True:
            await FallingEdge(line)
            await Timer(BIT_NS // 2, unit="ns")
            assert line.value == 0, "start bit shorter than half a bit"
            byte = 0
            for i in range(8):
                await Timer(BIT_NS, unit="ns")
                byte |= int(line.value) << i
            await Timer(BIT_NS, unit="ns")
            assert line.value == 1, "stop bit missing"
            for kind, v in self.decoder.feed(bytes([byte])):
                (self.records if kind == "record" else self.values).append(v)

    async def wait_records(self, n):
        while len(self.records) < n:
            await Timer(20 * BIT_NS, unit="ns")

    async def wait_records_bounded(self, n, shapes):
        """wait_records, failing after twice the time the records take on the line plus the post-frame
        latency bound of frames of the given shapes."""
        await with_timeout(self.wait_records(n), 2 * line_ns(n * RECORD_BYTES) + latency_ns(shapes), "ns")

    async def read(self, name):
        """A register read, failing after twice the time of request and answer (5 bytes) on the line plus
        1000 clocks for the link and lirs_regs."""
        await self.send(encode_read(name))
        n = len(self.values)

        async def answer():
            while len(self.values) == n:
                await Timer(10 * BIT_NS, unit="ns")

        await with_timeout(answer(), 2 * line_ns(len(encode_read(name)) + 5) + 1000 * CLK_NS, "ns")
        return self.values.pop()

    async def run(self, events):
        """Send the events on lirs.board's schedule; returns the records they produce."""
        steps, total = schedule(events)
        start = len(self.records)
        for data, need in steps:
            await self.wait_records(start + need)
            await self.send(data)
        await self.wait_records(start + total)
        return self.records[start:]

    async def run_bounded(self, events):
        """run(), failing after twice the time the bytes take on the line plus the post-frame latency
        bound of every frame (the schedule may wait for each frame's record)."""
        steps, total = schedule(events)
        line_bytes = sum(len(d) for d, _ in steps) + total * RECORD_BYTES
        shapes = [frame_shape(*ev[1:])[::-1] for ev in events if ev[0] == "beats"]
        return await with_timeout(self.run(events), 2 * line_ns(line_bytes) + latency_ns(shapes), "ns")


async def start(dut):
    """The oscillator, buttons released, the line idle; then the host once the board is out of reset."""
    Clock(dut.clk_25mhz, CLK_NS, unit="ns").start()
    dut.btn.value = 0
    dut.ftdi_txd.value = 1
    await Timer(1200 * CLK_NS, unit="ns")                  # PLL lock and the 1024-clock reset hold
    assert leds(dut)["running"], "board not out of reset"
    return Host(dut)


def leds(dut):
    v = int(dut.led.value)
    return dict(running=v >> 1 & 1, error=v >> 4 & 1, records=v >> 5)


@cocotb.test()
async def frames_and_registers(dut):
    """Random frames and configurations, 1-pixel frames, FRAME_H = 0 and a core reset: every record
    equals the model's; the registers read back over the link."""
    rng = make_rng(dut, "frames_and_registers")
    host = await start(dut)
    count = 4 if simlib.level() == "quick" else 24
    events = [("reset",)] + random_frames(int(rng.integers(1 << 32)), count, max_size=24)
    one = np.full((1, 1), 200, np.uint8)
    events += frame_events(one, {"THRESHOLD": 100, "MIN_AREA": 0}) * 3
    # FRAME_H = 0: each frame closes at the next start of frame, the last one only at the reset
    blob = np.where(np.add.outer(np.arange(9), np.arange(13)) % 5 < 3, 180, 20).astype(np.uint8)
    last = [("reset",)] + frame_events(blob.T.copy())     # its diagonal stripes are parts of their own
    events += frame_events(blob, {"FRAME_H": 0}) * 2 + last
    expected, _ = run_events("fixed", events, Params())
    since_reset = len(run_events("fixed", last, Params())[0])
    got = await host.run_bounded(events)
    assert len(got) == len(expected)
    for i, (g, e) in enumerate(zip(got, expected)):
        assert g == e, f"record {i}: words {[k for k in range(len(e)) if g[k] != e[k]]} differ"
    assert await host.read("ID") == ID
    assert await host.read("CONFIG") == config_word(Params())
    assert since_reset > 1
    assert await host.read("FRAMES") == since_reset        # records since the last reset
    assert await host.read("FRAME_H") == blob.shape[1]
    await host.send(encode_write("THRESHOLD", 0x1234567))
    assert await host.read("THRESHOLD") == 0x67            # 8-bit register
    assert leds(dut) == dict(running=1, error=0, records=len(expected) % 8)


@cocotb.test()
async def timeout_error_and_reset_button(dut):
    """A frame cut off by a pause is abandoned after the timeout and closed (truncated) by the next frame;
    an unknown command lights the error LED; FIRE1 resets the link and the core."""
    rng = make_rng(dut, "timeout_error_and_reset_button")
    host = await start(dut)
    img = rng.integers(0, 256, (6, 7)).astype(np.uint8)
    cut = 3 * 7 + 2                                          # beats sent before the pause
    await host.send(encode_reset() + encode_write("FRAME_H", 6) + encode_frame(*frame_beats(img))[:5 + cut])
    await Timer((TIMEOUT_CLOCKS + 1000) * CLK_NS, unit="ns")
    await host.send(encode_frame(*frame_beats(img)))
    await host.wait_records_bounded(2, [img.shape] * 2)
    beats = frame_beats(img)
    events = [("write", "FRAME_H", 6), ("beats",) + tuple(b[:cut] for b in beats), ("beats",) + beats]
    expected, _ = run_events("fixed", events, Params())
    assert host.records == expected
    assert leds(dut)["error"] == 0
    await host.send(b"?")
    await Timer(20 * BIT_NS, unit="ns")
    assert leds(dut)["error"] == 1
    dut.btn.value = 0b10
    await Timer(10 * CLK_NS, unit="ns")
    dut.btn.value = 0
    await Timer(1200 * CLK_NS, unit="ns")
    assert leds(dut) == dict(running=1, error=0, records=0)
    assert await host.read("FRAMES") == 0


def test_ulx3s_top():
    simlib.run("ulx3s_top", CORE + BOARD, {"CLK_MULT": CLK_MULT, "BAUD": BAUD, "TIMEOUT_MS": TIMEOUT_MS})
