"""The Python module against the oracles of the C++ tests, numpy shapes and dtypes, its errors,
and a figure's pixel hash against the CLI's (run by ctest: Python.Module)."""

import json
import math
import os
import subprocess
import tempfile

import numpy as np
import pytest

import gyrophase

SOURCE = os.environ["GYROPHASE_SOURCE_DIR"]
BINARY = os.environ["GYROPHASE_BINARY"]
STATIC = os.path.join(SOURCE, "assets", "scenes", "static_regulator.toml")


def test_speeds_match_the_static_regulators_closed_form():
    # Paper (2.10), corrected (docs/model.md §2): Omega1^2 = (tau(1-eps) - T)/(tau^2 T eps),
    # T = 0.05, eps = 0.05 in the scene; 1e-12 relative as in tests/sweep.
    scene = gyrophase.Scene.from_toml(STATIC)
    for tau in (0.1, 0.2, 0.3):
        result = gyrophase.spinup(scene.with_values({"suspension.tau": tau}))
        expected = math.sqrt((tau * 0.95 - 0.05) / (tau * tau * 0.05 * 0.05))
        assert len(result["speeds"]) == 1
        assert result["speeds"][0]["omega"] == pytest.approx(expected, rel=1e-12)
        assert result["speeds"][0]["stability"] == "unstable"
        assert isinstance(result["omega"], np.ndarray) and result["omega"].dtype == np.float64


def test_with_values_is_set_and_records_the_overrides():
    scene = gyrophase.Scene.default().with_values({"suspension.x.kappa": 80, "spin.omega": "stationary"})
    assert scene.overrides == ["suspension.x.kappa=80", 'spin.omega="stationary"']
    assert "with --set" in scene.name


def test_arrays_have_the_documented_shapes_and_dtypes():
    scene = gyrophase.Scene.default().with_values({"spin.n": [0.6, 0.3, 0.74]})
    columns = gyrophase.simulate(scene, t_end=1.0, dt=0.1)
    assert list(columns) == ["t", "L", "omega", "rho", "sigma", "nx", "ny", "nz", "h", "U2"]
    for name, column in columns.items():
        assert column.dtype == np.float64 and column.shape == (11,), name
    norm = columns["nx"] ** 2 + columns["ny"] ** 2 + columns["nz"] ** 2
    assert np.allclose(norm, 1.0, atol=1e-8)
    portrait = gyrophase.portrait(gyrophase.Scene.default(), orbits=2)
    assert portrait["equilibria"]["n"].shape == (len(portrait["equilibria"]["type"]), 3)
    assert portrait["orbits"][0]["points"].shape[1] == 3
    orbit = gyrophase.orbit(gyrophase.Scene.default(), start=(0.1, 0.9, 0.3))
    # -(M g e / L) <h> with M g e = 2, L = 10 in the default scene's [portrait] (as the CLI test)
    assert orbit["mean_sigma_rate"] == pytest.approx(-0.2 * orbit["mean_h"], rel=1e-12)


def test_simulate_methods_agree_and_a_bad_method_is_a_value_error():
    # 10 s of the default scene at rtol 1e-12: Adams and Verner 9(8) each reach about 1e-10
    # (global error over three nutation periods); 1e-8 leaves room for both.
    scene = gyrophase.Scene.default().with_values({"spin.omega": "stationary"})
    adams = gyrophase.simulate(scene, t_end=10.0, dt=1.0, rtol=1e-12)
    verner = gyrophase.simulate(scene, t_end=10.0, dt=1.0, rtol=1e-12, method="verner98")
    for column in ("nx", "ny", "nz", "L", "sigma"):
        assert np.allclose(verner[column], adams[column], rtol=1e-8, atol=1e-8), column
    with pytest.raises(ValueError, match="allowed: 'adams', 'bdf' or 'verner98'"):
        gyrophase.simulate(scene, t_end=1.0, method="rk4")


def test_input_errors_are_value_errors_with_the_clis_message():
    with pytest.raises(ValueError, match="unknown key"):
        gyrophase.Scene.from_toml("[rotor]\nmas = 1\n")
    with pytest.raises(ValueError, match="from --set"):
        gyrophase.Scene.default().with_values({"rotor.mass": -1})


def test_a_figures_pixel_hash_equals_the_clis():
    scene = gyrophase.Scene.default()
    image = gyrophase.figure(scene, "portrait", dpi=50)
    assert image.dtype == np.uint8 and image.shape[2] == 4
    with tempfile.TemporaryDirectory() as folder:
        png = os.path.join(folder, "p.png")
        subprocess.run([BINARY, "portrait", "-o", png, "--dpi", "50", "-q"], check=True)
        out = subprocess.run([BINARY, "hash", png, "--json", "-"], check=True,
                             capture_output=True, text=True).stdout
    assert gyrophase.pixel_hash(image) == json.loads(out)["images"][0]["pixel_hash"]
