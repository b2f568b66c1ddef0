"""The Python package against the physics and against the command line.

Run: pip install ./python && pytest python/tests
"""

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import hugmb

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "bench"))
import numpy_ik  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def d():
    return hugmb.Design()


def cli(*args):
    """The command line's JSON, if the binary is built (target/release or debug)."""
    for profile in ("release", "debug"):
        exe = ROOT / "target" / profile / "hugmb"
        if exe.exists():
            out = subprocess.run([str(exe), *args], capture_output=True, text=True, check=True)
            return json.loads(out.stdout)
    exe = shutil.which("hugmb")
    if exe is None:
        pytest.skip("the hugmb binary is not built")
    return json.loads(subprocess.run([exe, *args], capture_output=True, text=True, check=True).stdout)


def test_design_show_is_the_clis(d):
    assert d.show() == cli("design", "show", "--json")


def test_a_design_file_loads_and_a_bad_one_is_refused(tmp_path, d):
    f = tmp_path / "d.toml"
    f.write_text(d.toml())
    assert hugmb.Design(f).show() == d.show()
    f.write_text(d.toml().replace("L1_mm =", "L1_mm = -1.0 #", 1))
    with pytest.raises(hugmb.HugmbError, match="L1_mm"):
        hugmb.Design(f)
    with pytest.raises(hugmb.HugmbError):
        hugmb.Design(tmp_path / "missing.toml")


def test_ik_matches_the_cli_key_by_key(d):
    r = d.ik(10.0, -20.0)
    c = cli("ik", "--alpha", "10", "--beta", "-20", "--s", "0", "--json")
    for k in ("theta1_deg", "theta2_deg", "s_mm", "in_safe_range"):
        assert r[k] == pytest.approx(c[k], abs=1e-12), k
    for k in ("theta1_deg", "theta2_deg"):
        assert r["other_assembly"][k] == pytest.approx(c["other_assembly"][k], abs=1e-12)
    assert r["safe_theta1_deg"] == pytest.approx(c["safe_theta1_deg"])
    assert d.ik(10.0, -20.0, phase=True)["phase"] == c["phase"]


def test_ik_agrees_with_an_independent_numpy_implementation(d):
    rng = np.random.default_rng(7)
    a = rng.uniform(-25, 25, 20000)
    b = rng.uniform(-25, 25, 20000)
    s = rng.uniform(*d.stroke_range_mm, 20000)
    r = d.ik(a, b, s, errors="nan")
    ref = numpy_ik.ik(d.geometry_m, a, b, s)
    both = r["ok"] & np.isfinite(ref[0]) & np.isfinite(ref[1])
    assert both.mean() > 0.9
    # Where one fails, so does the other.
    assert np.array_equal(r["ok"], np.isfinite(ref[0]) & np.isfinite(ref[1]))
    for got, want in zip(
        (r["theta1_deg"], r["theta2_deg"], r["other_assembly"]["theta1_deg"], r["other_assembly"]["theta2_deg"]),
        ref,
    ):
        assert np.max(np.abs(got[both] - want[both])) < 1e-9


def test_one_stroke_for_all_poses_equals_that_stroke_repeated(d):
    a = np.linspace(-20.0, 20.0, 4099)
    b = np.linspace(-25.0, 25.0, 4099)
    one = d.ik(a, b, 2.0, errors="nan")
    many = d.ik(a, b, np.full(a.shape, 2.0), errors="nan")
    for k in ("theta1_deg", "theta2_deg", "s_mm", "ok", "in_safe_range"):
        np.testing.assert_array_equal(one[k], many[k])
    np.testing.assert_array_equal(
        one["other_assembly"]["theta1_deg"], many["other_assembly"]["theta1_deg"]
    )
    assert one["ok"].all() and (one["s_mm"] == 2.0).all()
    with pytest.raises(ValueError, match="stroke"):
        d.ik(a, b, 50.0)


def test_fk_inverts_ik_over_a_grid_and_keeps_the_shape(d):
    a, b = np.meshgrid(np.linspace(-20, 20, 9), np.linspace(-20, 20, 7), indexing="ij")
    r = d.ik(a, b)
    assert r["theta1_deg"].shape == (9, 7)
    f = d.fk(r["theta1_deg"], r["theta2_deg"])
    assert f["alpha_deg"].shape == (9, 7) and f["apex_mm"].shape == (9, 7, 3)
    np.testing.assert_allclose(f["alpha_deg"], a, atol=1e-9)
    np.testing.assert_allclose(f["beta_deg"], b, atol=1e-9)


def test_jacobian_is_the_derivative_of_ik(d):
    a, b, h = 8.0, -12.0, 1e-5
    j = d.jacobian(a, b)
    up_a, dn_a = d.ik(a + h, b), d.ik(a - h, b)
    up_b, dn_b = d.ik(a, b + h), d.ik(a, b - h)
    num = np.array([
        [(up_a[k] - dn_a[k]) / (2 * h), (up_b[k] - dn_b[k]) / (2 * h)]
        for k in ("theta1_deg", "theta2_deg")
    ])
    np.testing.assert_allclose(j["I"], num, rtol=1e-6, atol=1e-8)
    np.testing.assert_allclose(j["I"] @ j["I_inv"], np.eye(2), atol=1e-9)


def test_unreachable_poses_raise_with_the_clis_message_or_give_nan(d):
    with pytest.raises(hugmb.HugmbError, match=r"pose 1: ik at alpha = 0 deg, beta = -30 deg.*give --s -5\.5"):
        d.ik([0.0, 0.0], [-20.0, -30.0])
    r = d.ik([0.0, 0.0], [-20.0, -30.0], errors="nan")
    assert list(r["ok"]) == [True, False] and np.isnan(r["theta1_deg"][1])
    # Left to choose, the stroke reaches it (Phase II), as the vehicle does.
    c = d.ik(0.0, -30.0, None)
    assert c["s_chosen"] and c["ok"] and c["s_mm"] < 0
    with pytest.raises(hugmb.HugmbError, match="stroke"):
        d.fk(0.0, 0.0, 1e3)
    with pytest.raises(hugmb.HugmbError, match="errors"):
        d.ik(0.0, 0.0, errors="ignore")
    with pytest.raises(ValueError):
        d.ik(np.nan, 0.0)


def test_driving_range_is_the_clis(d):
    r, c = d.driving_range(), cli("range", "--json")
    for k in ("safe_min_deg", "safe_max_deg"):
        assert r[k] == pytest.approx(c[k], abs=1e-12)


def test_torque_formulations_agree_and_bad_profiles_are_named(d):
    t = d.torque("fast", n=51)
    assert t["formulations_max_diff_Nm"] < 1e-6
    assert t["samples"]["exact_Nm"].shape == (51, 2)
    with pytest.raises(hugmb.HugmbError, match="uniform-velocity"):
        d.torque("slow")


def test_control_tracks_and_refuses_a_long_run(d):
    c = d.control("rbf-smc", "paper", duration_s=2.0)
    assert 0 < c["rmse_theta1_deg"] < 5
    assert c["samples"]["t_s"].shape == c["samples"]["theta1_deg"].shape
    with pytest.raises(hugmb.HugmbError, match="duration"):
        d.control(duration_s=30.0)
    with pytest.raises(hugmb.HugmbError, match="rbf-smc"):
        d.control("lqr")


def test_control_observer_sensor_and_held_start_match_the_cli(d):
    kw = dict(duration_s=2.0, observer="kalman-dob", sensor="ideal", settle_s=1.0)
    c = d.control("rbf-smc", "consistent", **kw)
    c_cli = cli(
        "control", "--reference", "consistent", "--duration", "2", "--observer",
        "kalman-dob", "--sensor", "ideal", "--settle", "1", "--json",
    )
    assert c["observer"] == c_cli["observer"] == "kalman-dob"
    assert c["sensor"] == "ideal" and c["settle_s"] == 1.0
    assert c["rmse_theta1_deg"] == pytest.approx(c_cli["rmse_theta1_deg"], rel=1e-12)
    with pytest.raises(hugmb.HugmbError, match="kalman-dob"):
        d.control(observer="luenberger")
    with pytest.raises(hugmb.HugmbError, match="settle"):
        d.control(settle_s=-1.0)


def test_a_turn_matches_the_cli_and_turns_to_starboard(d):
    t = d.turn(-30.0, duration_s=200.0)
    c = cli("vehicle", "turn", "--beta", "-30", "--duration", "200", "--json")
    assert t["turning_radius_m"] == pytest.approx(c["turning_radius_m"], rel=1e-12)
    assert t["hydro"] == c["hydro"] == "cfd"
    assert t["hydro_table"] == c["hydro_table"]
    assert "default-table-spalding.csv" in t["hydro_table"]
    yaw = np.unwrap(np.radians(t["samples"]["yaw_deg"]))
    assert yaw[-1] > yaw[0]  # bow to starboard (beta < 0) turns the glider to starboard
    with pytest.raises(hugmb.HugmbError, match="dt_s"):
        d.turn(-30.0, dt_s=1e-6)
    with pytest.raises(hugmb.HugmbError, match="hydro"):
        d.turn(-30.0, hydro="potential")


def test_depth_hold_stays_in_its_band(d):
    r = d.depth_hold(duration_s=300.0)
    depth = r["samples"]["depth_m"]
    assert np.all(np.isfinite(depth)) and abs(depth[-1] - 10.0) < 0.5
