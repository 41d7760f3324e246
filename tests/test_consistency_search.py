"""The sequential search for band plants (``common.consistency_search``) on a toy seed row whose band is a
small corner of the priors that a coarse design misses: it finds it, deterministically, and stops there;
the reflection keeps every point inside the cube."""

import numpy as np

from common.consistency_search import reflected, search

ASSUMPTIONS = [{"id": f"a{i}", "key": f"plant.a{i}", "value": 0.5, "range": [0.0, 1.0]} for i in range(2)]
#: two calibration rows, each in the band (a factor of two) only near a = (0.9, 0.9)
CALIBRATION = [{"id": f"r{i}", "value": 1.0, "role": "check",
                "reproduced": {"table": "t", "row": "r", "column": f"c{i}"}} for i in range(2)]  # fmt: skip


def toy_row(cfg: dict, seed: int) -> dict:
    a = np.array([cfg["plant"]["a0"], cfg["plant"]["a1"]])
    values = 1.0 + 40.0 * np.abs(a - 0.9)  # within a factor of two where |a_i - 0.9| <= 0.025
    return {"tables": {"t": {"r": {f"c{i}": float(v) for i, v in enumerate(values)}}}, "outcomes": {}}


def first_rows(samples: int, design_seed: int) -> list[dict]:
    from common.consistency_search import design_units

    units = design_units(ASSUMPTIONS, samples, design_seed)
    return [toy_row({"plant": {"a0": u[0], "a1": u[1]}}, 0) for u in units]


def test_reflection_folds_points_back_into_the_cube():
    np.testing.assert_allclose(reflected(np.array([-0.2, 0.3, 1.3, 2.4])), [0.2, 0.3, 0.7, 0.4])
    assert reflected(np.array([1.0]))[0] < 1.0


def test_the_search_finds_a_band_corner_the_design_misses_and_stops():
    spec = {"samples": 20, "design_seed": 7, "distance_cap": 2.302585,
            "search": {"generations": 8, "per_generation": 40, "elites": 5}}  # fmt: skip
    cfg = {"plant": {"a0": 0.5, "a1": 0.5}}
    first = first_rows(spec["samples"], spec["design_seed"])
    result = search(toy_row, cfg, ASSUMPTIONS, CALIBRATION, first, spec)
    assert result["generations"][0]["in_band"] == 0 and result["found"]
    last = result["generations"][-1]["generation"]
    assert all(p["generation"] == last for p in result["found"])  # it stopped after the first band generation
    for plant in result["found"]:
        assert all(abs(plant["changes"][f"plant.a{i}"] - 0.9) <= 0.025 for i in range(2))
    again = search(toy_row, cfg, ASSUMPTIONS, CALIBRATION, first, spec)
    assert again == result
