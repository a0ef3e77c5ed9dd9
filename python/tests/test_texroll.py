"""The Python package against the CLI (issue 15): the same numbers to
1e-12, the same error messages, and no crash on any bytes."""

from __future__ import annotations

import json
import os
import random
import subprocess
import threading
from pathlib import Path

import numpy as np
import pytest

import texroll

ROOT = Path(__file__).resolve().parents[2]
SHARED = ROOT.parent / "shared" / "data" / "captif_slp_chipseal_station1.dat"
TEXROLL = os.environ.get("TEXROLL_BIN", str(ROOT / "target" / "ci" / "texroll"))


def cli(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([TEXROLL, *args], capture_output=True, text=True)


def cli_json(*args: str) -> dict:
    out = cli(*args, "--json")
    assert out.returncode == 0, out.stderr
    return json.loads(out.stdout)


def close(a: float, b: float, rel: float = 1e-12) -> bool:
    return abs(a - b) <= rel * max(abs(a), abs(b))


@pytest.fixture(scope="module")
def shared() -> texroll.Profile:
    return texroll.read_profile(SHARED)


def test_the_reader_gives_the_clis_profile(shared: texroll.Profile) -> None:
    native = cli_json("metrics", str(SHARED))
    assert shared.heights_mm.dtype == np.float64
    assert len(shared.heights_mm) == native["samples"]
    assert close(shared.spacing_mm, native["spacing_mm"])
    assert shared.report == native["read"]
    assert shared.dropout.sum() == native["interpolated_points"]


def test_metrics_equal_the_clis_to_1e_12(shared: texroll.Profile) -> None:
    native = cli_json("metrics", str(SHARED))
    m = texroll.metrics(shared.heights_mm, shared.spacing_mm, start_mm=shared.start_mm)
    for key in ("mpd_mm", "etd_mm", "rms_mm", "ra_mm", "rsk", "rku", "lmi_db", "lma_db", "lme_db"):
        assert close(m[key], native[key]), (key, m[key], native[key])
    assert m["valid_segments"] == native["valid_segments"]
    levels = m["spectrum"]["level_db"]
    assert all(close(a, b) for a, b in zip(levels, native["spectrum"]["level_db"]))


def test_rrc_equals_the_clis_to_1e_12(shared: texroll.Profile) -> None:
    native = cli_json("rrc", str(SHARED))
    r = texroll.rrc(shared.heights_mm, shared.spacing_mm, start_mm=shared.start_mm)
    for key in ("rrc_total", "rrc_texture", "power_w", "mean_contact_force_n", "final_offset_m", "mpd_mm"):
        assert close(r[key], native[key]), (key, r[key], native[key])
    assert r["converged"] and r["contact_nodes"] == native["contact_nodes"]
    assert "histories" not in r
    # The operating point by keyword is the CLI's --speed-kmh.
    slow = cli_json("rrc", str(SHARED), "--speed-kmh", "50")
    r50 = texroll.rrc(shared.heights_mm, shared.spacing_mm, start_mm=shared.start_mm, speed_kmh=50)
    assert close(r50["rrc_texture"], slow["rrc_texture"])


def test_every_parameter_of_the_table_is_a_keyword_as_the_clis_flag(shared: texroll.Profile) -> None:
    table = {p["flag"].replace("-", "_"): p for p in texroll.parameters()}
    assert {"tread_loss_factor", "belt_damping_ratio", "inflation_kpa", "max_revolutions", "windows"} <= set(table)
    # Each keyword lands in its field, scaled from the flag's unit.
    r = texroll.make_request(inflation_kpa=220, windows=2, contact_margin_mm=20, belt_damping_ratio=0.05)
    assert r["tyre"]["tyre"]["inflation_pa"] == 220e3
    assert r["run"]["measured_windows"] == 2
    assert abs(r["tyre"]["grid"]["contact_margin_m"] - 0.02) < 1e-15
    assert r["tyre"]["tyre"]["damping_ratio"] == 0.05
    # Either/or (issue 27): the ratio takes α's place; both in one request are refused.
    assert "damping_alpha_per_s" not in r["tyre"]["tyre"]
    both = texroll.make_request()
    both["run"]["tread"]["loss_factor"] = 0.2
    with pytest.raises(texroll.TexrollError, match="run.tread.damping_ns_per_m"):
        texroll.rrc(shared.heights_mm, shared.spacing_mm, start_mm=shared.start_mm, request=both)
    # A run with one is the CLI's run with the flag.
    native = cli_json("rrc", str(SHARED), "--tread-loss-factor", "0.2")
    run = texroll.rrc(shared.heights_mm, shared.spacing_mm, start_mm=shared.start_mm, tread_loss_factor=0.2)
    assert close(run["rrc_texture"], native["rrc_texture"]), (run["rrc_texture"], native["rrc_texture"])
    with pytest.raises(texroll.TexrollError, match="run.tread.loss_factor"):
        texroll.make_request(tread_loss_factor=0.9)
    # The local indentation's loss (issue 29): the CLI's --indentation-loss-factor, its energy a part of its own.
    native = cli_json("rrc", str(SHARED), "--indentation-loss-factor", "0.2")
    run = texroll.rrc(shared.heights_mm, shared.spacing_mm, start_mm=shared.start_mm, indentation_loss_factor=0.2)
    assert close(run["rrc_texture"], native["rrc_texture"]), (run["rrc_texture"], native["rrc_texture"])
    assert run["energy"]["texture_parts"]["indentation_w"] > 0
    # The tyre's construction is in the table too: radius_mm= is --radius-mm.
    r = texroll.make_request(radius_mm=330, ring_damping_ratio=0.06)
    assert r["tyre"]["tyre"]["radius_m"] == 0.33
    assert r["tyre"]["tyre"]["ring"]["damping_ratio"] == 0.06
    with pytest.raises(texroll.TexrollError, match="tyre.tyre.radius_m"):
        texroll.make_request(radius_mm=700)


TIR = ROOT / "tests" / "golden" / "tno_205_60_r15_keys.tir"


def test_a_tyre_file_is_the_clis_tyre_file(shared: texroll.Profile) -> None:
    # tyre_file= is the CLI's --tyre-file: the fitted tyre's ring, and the
    # smooth-road RRC of its rolling-resistance moment (0.00965 at 4100 N,
    # 2 bar, 80 km/h: ../shared/SOURCES.md §2).
    r = texroll.make_request(tyre_file=TIR)
    assert r["tyre"]["file"] == TIR.read_text()
    native = cli_json("rrc", str(SHARED), "--tyre-file", str(TIR))
    run = texroll.rrc(shared.heights_mm, shared.spacing_mm, start_mm=shared.start_mm, tyre_file=TIR)
    assert close(run["rrc_texture"], native["rrc_texture"]), (run["rrc_texture"], native["rrc_texture"])
    assert run["rrc_smooth_from_file"] and abs(run["rrc_smooth"] - 0.00965) < 1e-5
    # A construction keyword with the file is the run's over the file's, as the CLI's flag.
    over = cli_json("rrc", str(SHARED), "--tyre-file", str(TIR), "--ring-damping-ratio", "0.06")
    damped = texroll.rrc(shared.heights_mm, shared.spacing_mm, start_mm=shared.start_mm, tyre_file=TIR, ring_damping_ratio=0.06)
    assert close(damped["rrc_texture"], over["rrc_texture"]), (damped["rrc_texture"], over["rrc_texture"])
    assert not close(damped["rrc_texture"], native["rrc_texture"])
    # A model keeps the file's tyre: two profiles, one tyre built.
    model = texroll.Model(r)
    for _ in range(2):
        model.rrc(shared.heights_mm, shared.spacing_mm, shared.start_mm, False)
    assert model.tyres_built == 1
    broken = texroll.make_request(request={"tyre": {"file": TIR.read_text().replace("BELT_MASS", "BELT_MASSX")}})
    with pytest.raises(texroll.TexrollError, match=r"tyre.file: .*\[INERTIA\] BELT_MASS is missing"):
        texroll.rrc(shared.heights_mm, shared.spacing_mm, start_mm=shared.start_mm, request=broken)


def test_a_model_builds_its_tyre_once_for_runs_on_one_grid(shared: texroll.Profile) -> None:
    model = texroll.Model(texroll.make_request(speed_kmh=80))
    a = model.rrc(shared.heights_mm, shared.spacing_mm, shared.start_mm)
    b = model.rrc(shared.heights_mm, shared.spacing_mm, shared.start_mm)
    assert model.tyres_built == 1
    assert a["rrc_texture"] == b["rrc_texture"]


def test_rrc_along_a_long_road_is_the_clis_per_segment(tmp_path: Path) -> None:
    heights = texroll.synth("DAC", 7, length_m=11.0, spacing_mm=0.5)
    path = tmp_path / "dac.csv"
    path.write_text("x [mm],z [mm]\n" + "".join(f"{i * 0.5:.1f},{float(z)!r}\n" for i, z in enumerate(heights)))
    native = cli_json("rrc", str(path), "--segment-length-m", "5.5")
    r = texroll.rrc_along(heights, 0.5, segment_m=5.5)
    assert len(r["segments"]) == len(native["segments"]) == 2
    for s, n in zip(r["segments"], native["segments"]):
        assert close(s["rrc_texture"], n["rrc_texture"]), (s, n)
        assert s["converged"] == n["converged"]
        assert close(s["end_m"], n["end_m"])
    assert close(r["rrc_texture"], native["rrc_texture"])


def test_a_profile_shorter_than_a_segment_is_one_segment(shared: texroll.Profile) -> None:
    r = texroll.rrc_along(shared.heights_mm, shared.spacing_mm, start_mm=shared.start_mm)
    assert len(r["segments"]) == 1
    assert r["segments"][0]["rrc_texture"] == r["rrc_texture"]
    assert close(r["segments"][0]["end_m"], (len(shared.heights_mm) - 1) * shared.spacing_mm / 1e3)


def test_a_bad_file_raises_texroll_error_with_the_clis_message(tmp_path: Path) -> None:
    bad = tmp_path / "bad.csv"
    bad.write_text("x,z\n0,1\n1,2\n2,oops\n")
    out = cli("metrics", str(bad))
    assert out.returncode != 0
    with pytest.raises(texroll.TexrollError) as e:
        texroll.read_profile(bad)
    assert str(e.value) in out.stderr, (str(e.value), out.stderr)
    assert "line 4" in str(e.value)


def test_bad_parameters_raise_texroll_error_naming_them(shared: texroll.Profile) -> None:
    with pytest.raises(texroll.TexrollError, match="speed_kmh"):
        texroll.rrc(shared.heights_mm, shared.spacing_mm, speed_kmh=-5)
    with pytest.raises(texroll.TexrollError, match=r"heights_mm\[2\]"):
        texroll.metrics([0.0, 1.0, float("nan"), 0.0], 1.0)
    with pytest.raises(texroll.TexrollError, match="spacing_mm"):
        texroll.metrics(np.zeros(1000), 0.0)
    # Shorter than one ISO 13473-1 baseline (the reader's limit), or empty.
    for heights in ([], [0.1, -0.1] * 50):
        with pytest.raises(texroll.TexrollError, match="100 mm"):
            texroll.rrc(heights, 0.5)
    with pytest.raises(texroll.TexrollError, match="request"):
        texroll.Model({"run": {"max_revolutions": "many"}})
    with pytest.raises(texroll.TexrollError):
        texroll.synth("no such surface", 1)
    with pytest.raises(TypeError, match="unknown reading option"):
        texroll.read_profile(SHARED, unit="mm")
    # A misspelt or misplaced parameter is refused, not ignored.
    with pytest.raises(TypeError, match="max_revolution"):
        texroll.rrc(shared.heights_mm, shared.spacing_mm, max_revolution=20)
    with pytest.raises(TypeError, match="unevenness_cutoff_mm"):
        texroll.rrc(shared.heights_mm, shared.spacing_mm, unevenness_cutoff_mm=None)
    with pytest.raises(TypeError, match="tyres"):
        texroll.make_request({"tyres": {}})


def test_no_crash_on_random_bytes() -> None:
    rng = random.Random(15)
    base = SHARED.read_bytes()[:4000]
    for k in range(400):
        if k % 2:
            data = bytes(rng.randrange(256) for _ in range(rng.randrange(0, 600)))
        else:
            data = bytearray(base)
            for _ in range(rng.randrange(1, 20)):
                data[rng.randrange(len(data))] = rng.randrange(256)
            data = bytes(data)
        try:
            p = texroll.read_profile(data)
        except texroll.TexrollError:
            continue
        assert np.isfinite(p.heights_mm).all()
        try:
            texroll.metrics(p.heights_mm, p.spacing_mm, start_mm=p.start_mm)
        except texroll.TexrollError:
            pass


def test_runs_release_the_gil(shared: texroll.Profile) -> None:
    # While a run holds no GIL, another Python thread keeps running: its
    # longest pause is a small part of the run. A run that held the GIL
    # would stop it for the whole run (about a second).
    import time

    stamps: list = []
    done = threading.Event()

    def counter() -> None:
        while not done.is_set():
            stamps.append(time.perf_counter())

    t = threading.Thread(target=counter)
    t.start()
    time.sleep(0.05)
    start = time.perf_counter()
    texroll.rrc(shared.heights_mm, shared.spacing_mm, start_mm=shared.start_mm, speed_kmh=60)
    end = time.perf_counter()
    done.set()
    t.join()
    during = [x for x in stamps if start <= x <= end]
    gaps = np.diff([start, *during, end])
    assert gaps.max() < 0.3 * (end - start), (gaps.max(), end - start)


def test_threads_give_the_sequential_results(shared: texroll.Profile) -> None:
    speeds = [50.0, 70.0]
    alone = [texroll.rrc(shared.heights_mm, shared.spacing_mm, speed_kmh=v)["rrc_texture"] for v in speeds]
    out = [None, None]

    def run(k: int) -> None:
        out[k] = texroll.rrc(shared.heights_mm, shared.spacing_mm, speed_kmh=speeds[k])["rrc_texture"]

    threads = [threading.Thread(target=run, args=(k,)) for k in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert out == alone


def test_savings_of_two_runs_is_the_clis() -> None:
    # Issue 32: ΔRRC · W · 1000 m at the wheel, then fuel by TRB SR 286's elasticity.
    s = texroll.savings(0.0105, 0.0095, aadt=8000, years=20, fuel_price_per_l=1.8)
    assert abs(s["per_vehicle_km"]["wheel_work_kj"]["central"] - 16.4) < 1e-9
    native = cli_json(
        "savings", "--rrc-reference", "0.0105", "--rrc-surface", "0.0095",
        "--aadt", "8000", "--years", "20", "--fuel-price-per-l", "1.8",
    )["savings"]
    assert s == native
    assert any("TRB Special Report 286" in t for t in s["sources"])
    with pytest.raises(texroll.TexrollError, match="car_share"):
        texroll.savings(0.0105, 0.0095, car_share=2)
    with pytest.raises(texroll.TexrollError, match="aadtt"):
        texroll.savings(0.0105, 0.0095, aadtt=8000)
    # Two runs: the car is four tyres at their load; runs at two loads are refused.
    a = {"rrc_total": 0.0105, "rrc_texture_standard_error": None, "speed_kmh": 80.0, "load_n": 5000.0}
    b = dict(a, rrc_total=0.0095)
    heavy = texroll.savings(a, b)
    assert abs(heavy["per_vehicle_km"]["wheel_work_kj"]["central"] - 0.001 * 4 * 5000) < 1e-9
    with pytest.raises(texroll.TexrollError, match="load_n"):
        texroll.savings(a, dict(b, load_n=4100.0))
    # A campaign's line: with a = 0 the fuel does not depend on b, the wheel work does.
    cal = texroll.savings(0.0105, 0.0095, calibration=(0.0, (1.5, 2.0, 2.5)))
    assert abs(cal["per_vehicle_km"]["wheel_work_kj"]["central"] - 32.8) < 1e-9
    assert abs(cal["per_vehicle_km"]["fuel_ml"]["central"] - s["per_vehicle_km"]["fuel_ml"]["central"]) < 1e-12
    # numpy scalars, as a pandas frame gives them, are numbers.
    r = texroll.make_request()
    r["run"]["tread"]["damping_ns_per_m"] = np.int64(4)
    assert texroll._model(r) is not None
