"""Engines that agree or refuse: the checks of every setting, in one place for every engine, and the
limits of the core."""

import math

import pytest

from lirs import engines, jsonio
from lirs import measure as M
from lirs.angles import angle_diff
from lirs.config import LirsConfig
from lirs.errors import LirsError
from lirs.fixed.params import Params
from lirs.preprocess import PreprocessConfig, find_parts
from lirs.scene import Placement, Scene, render

PRE = PreprocessConfig()


# --- engines that agree or refuse ----------------------------------------------------------------------------

def test_core_with_enough_lines_agrees_and_the_default_core_refuses():
    cfg = LirsConfig(alpha_deg=5.0, iter_limit=8, eq_thr=0.2)
    img = render(Scene(400, 400, [Placement("l_bracket", 200.3, 199.8, 33.0, 300)]))[0]
    (fl,) = M.measure_image(img, cfg)
    (fx,) = engines.measure_parts(find_parts(img, cfg, PRE, pad=engines.ROI_PAD), cfg, "fixed", PRE,
                                  Params(N_LINES=8))
    assert fl["lirs"]["n"] == fx["lirs"]["n"] == 3 and fl["status"] == fx["status"] == []
    assert abs(angle_diff(fl["direction_deg"], fx["direction_deg"])) < 0.01
    with pytest.raises(LirsError, match="N_LINES = 2"):
        engines.measure_image(img, cfg, "fixed")


@pytest.mark.parametrize("field,value", [
    ("threshold", 256), ("threshold", True), ("threshold", 127.5), ("alpha_deg", 0.0), ("alpha_deg", 180.0),
    ("alpha_deg", "90"), ("alpha_deg", math.nan), ("iter_limit", 0), ("iter_limit", 256), ("iter_limit", 2.0),
    ("eq_thr", -0.01), ("cs_thr", 1.01), ("iso_thr", math.inf), ("min_area", -1), ("min_area", 2 ** 32),
    ("min_area", None), ("ref_angle_deg", math.inf), ("polarity", "grey"),
])
def test_every_setting_is_checked(field, value):
    with pytest.raises(LirsError, match=field):
        LirsConfig(**{field: value})


@pytest.mark.parametrize("field,value", [("open_px", 65), ("close_px", -1), ("min_blob", 0), ("threshold", 300),
                                         ("open_px", 1.5)])
def test_every_preprocessing_setting_is_checked(field, value):
    with pytest.raises(LirsError, match=field):
        PreprocessConfig(**{field: value})


def test_range_limits_are_accepted():
    cfg = LirsConfig(threshold=255, alpha_deg=179.9, iter_limit=255, eq_thr=0.0, cs_thr=1.0, min_area=0,
                     ref_angle_deg=-720.0)
    assert cfg.iter_limit == 255 and PreprocessConfig(open_px=64, close_px=64).open_px == 64


def test_json_output_refuses_nan():
    assert jsonio.dumps({"a": [1.5, None]}) == '{"a": [1.5, null]}'
    with pytest.raises(LirsError, match="not a finite number"):
        jsonio.dumps({"a": math.nan})
