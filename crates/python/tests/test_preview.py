"""The road ahead from Python: with `preview.distance_m` > 0 a Python controller's measurements
hold the look-ahead sensor's heights, which are the road the run then drives."""

import numpy as np

import kangaroo


class Watch:
    """Commands nothing; keeps what it measured."""

    def __init__(self):
        self.seen = []

    def update(self, t, m):
        self.seen.append(dict(m))
        return [0.0, 0.0, 0.0]


def test_the_heights_ahead_are_the_road_the_tyre_then_meets():
    model = kangaroo.Model().set("preview.distance_m", 0.5)
    c = Watch()
    r = kangaroo.simulate(model, road="iso8608:class=C", speed_kmh=60, duration=0.5, seed=3, controller=c)
    road = r["road_z_m"]
    first = c.seen[0]
    # 0.5 m at one sample's travel (60 km/h × 1 ms = 16.7 mm): 30 spacings, 31 heights.
    assert len(first["preview_heights_m"]) == 31
    assert first["preview_start_m"] == 0.0
    np.testing.assert_allclose(first["preview_spacing_m"], 60 / 3.6 * 1e-3, rtol=1e-12)
    for k in (0, 100, 300):
        heights = np.array(c.seen[k]["preview_heights_m"])
        # The height j spacings ahead at sample k is under the tyre at sample k + j.
        np.testing.assert_allclose(heights, road[k : k + 31], atol=1e-9, err_msg=f"sample {k}")


def test_without_a_look_ahead_there_are_no_heights():
    c = Watch()
    kangaroo.simulate(kangaroo.Model(), road="iso8608:class=C", duration=0.05, controller=c)
    assert "preview_heights_m" not in c.seen[0]
