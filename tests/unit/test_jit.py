"""The compile-time vectoriser setting changes speed, not numbers, and keeps stderr clean."""

import json
import os
import subprocess
import sys

from fibrerun._jit import hot_loop_vectorisation

# One short run per scheme and solver, alone and (thesis scheme) as a block of three, printed
# as the exact bits of the final states.
RUN = """
import json, sys
import fibrerun._jit, fibrerun.simulation
if sys.argv[1] == "llvm-default":
    import contextlib
    fibrerun.simulation.hot_loop_vectorisation = lambda *options: contextlib.nullcontext()
from fibrerun import load_scene, run_scene
from fibrerun.simulation import run_scenes
out = {}
for label, extra in [("thesis", {}), ("listing+corr", {"integrator": {"tridiagonal": "listing"}}),
                     ("li-bdf2", {"integrator": {"scheme": "li-bdf2", "dt": 0.01}})]:
    effects = ["drag", "inertia", "stretching", "bending", "no_slip"] + (["angular_correction"] if "corr" in label else [])
    scene = {"fibre": {"elements": 10, "k_el": 300.0, "Re_p": 0.15}, "start": {"tilt_deg": 20.0},
             "effects": effects, "integrator": {"dt": 1e-4, **extra.get("integrator", {})}, "stop": {"t_end": 3.0}}
    out[label] = [v.hex() for v in run_scene(load_scene(scene)).final_state.ravel().tolist()]
    block = run_scenes([load_scene({**scene, "fibre": {**scene["fibre"], "k_el": k}}) for k in (200.0, 300.0, 400.0)])
    out[label + " block"] = [v.hex() for r in block for v in r.final_state.ravel().tolist()]
print(json.dumps(out))
"""


def _final_states(mode: str, cache: str) -> dict:
    env = {**os.environ, "NUMBA_CACHE_DIR": cache}
    done = subprocess.run([sys.executable, "-c", RUN, mode], env=env, capture_output=True, text=True, check=True)
    return json.loads(done.stdout.splitlines()[-1])


def test_fixed_vector_width_gives_the_same_bits_as_llvms_choice(tmp_path):
    forced = _final_states("fixed-width", str(tmp_path / "fixed"))
    default = _final_states("llvm-default", str(tmp_path / "default"))
    assert forced == default
    assert len(forced["thesis"]) > 10


def test_vectoriser_remarks_are_dropped_and_other_output_passed_on(capfd):
    with hot_loop_vectorisation():
        os.write(2, b"remark: <unknown>:0:0: loop not vectorized: value used outside the loop\n")
        os.write(2, b"a real warning\n")
    err = capfd.readouterr().err
    assert "a real warning" in err
    assert "loop not vectorized" not in err


def test_stderr_is_restored_after_an_error_inside(capfd):
    try:
        with hot_loop_vectorisation():
            raise RuntimeError("compile failed")
    except RuntimeError:
        pass
    os.write(2, b"after\n")
    assert "after" in capfd.readouterr().err
