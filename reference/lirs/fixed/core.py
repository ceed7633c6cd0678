# SPDX-License-Identifier: Apache-2.0
"""The whole core as one beat-level model: register file, streaming stage, part_label and post-frame stage.

    core = Core(Params())
    core.write("THRESHOLD", 100)
    results = core.feed(tdata, tuser, tlast)     # the Results of every frame closed by these beats:
                                                 # one per kept part, or one `empty` record

`frame_beats` turns an image into the beats of one well-formed frame.
"""

import numpy as np

from .params import Params
from .parts import part_label
from .post import post_frame
from .stream import FrameCtrl


class Core:
    def __init__(self, params=None, per_row=False):
        self.params = params or Params()
        self.per_row = per_row
        self.ctrl = FrameCtrl(self.params)
        self.frames = 0

    def reset(self):
        """Synchronous reset: a frame in progress is abandoned without a record."""
        self.ctrl.reset()
        self.frames = 0

    def write(self, name, value):
        self.ctrl.write(name, value)

    @property
    def regs(self):
        return dict(self.ctrl.regs)

    @property
    def dropped(self):
        return self.ctrl.dropped

    def feed(self, data, user, last):
        out = [post_frame(pd, self.params, self.per_row)
               for fd in self.ctrl.feed(data, user, last) for pd in part_label(fd, self.params)]
        self.frames += len(out)
        return out


def frame_beats(image):
    """Beats (tdata, tuser, tlast) of one frame: start of frame on the first pixel, end of line on each last."""
    img = np.ascontiguousarray(image, dtype=np.uint8)
    h, w = img.shape
    user = np.zeros(h * w, dtype=bool)
    user[0] = True
    last = np.zeros((h, w), dtype=bool)
    last[:, -1] = True
    return img.ravel(), user, last.ravel()
