"""Side-by-side speed of the landing simulator and JSBSim 1.3.3, in one run.

The yardstick (issue 10): JSBSim's own Boeing 737 runway script
(scripts/b737_runway_new.xml: the 737 on its gear, trimmed on the ground,
braking left, right and both, engines started and run up), 60 simulated
seconds integrated at 200 Hz from Python (the script's own step is 120 Hz;
the issue set 200 Hz), timed in CPU seconds (`time.process_time`) around the
`run()` loop only: loading the aircraft and the script and `run_ic()` are
outside the clock, the Python call per step inside it. Ours: the simulator
crate's `landing_speed` example (the thesis's wet landing to the stop,
simulator + FDR + estimator in-process, exactly what `runway-mu land
--in-process` runs), in process CPU time with the aircraft files parsed
before the clock and the simulator's set-up and ground trim inside it. Best
of the repeats on both sides. Prints both, the ratio (> 1: we are faster)
and, for fairness the other way, JSBSim at the script's own 120 Hz.

Usage: python tests/bench/bench_jsbsim.py PATH/TO/landing_speed [repeats] [step rate Hz] [wheel sub-steps]
(scripts/bench-jsbsim.sh installs jsbsim==1.3.3 in the test venv and builds
the release example first.)
"""

import json
import os
import subprocess
import sys
import time

import jsbsim

JSBSIM_RATE_HZ = 200.0
JSBSIM_SIM_S = 60.0


class _Quiet:
    """Silence JSBSim's C++ console output (script event notices) on fd 1."""

    def __enter__(self):
        sys.stdout.flush()
        self.saved = os.dup(1)
        self.null = os.open(os.devnull, os.O_WRONLY)
        os.dup2(self.null, 1)

    def __exit__(self, *exc):
        os.dup2(self.saved, 1)
        os.close(self.null)
        os.close(self.saved)


def jsbsim_ms_per_sim_s(rate_hz=JSBSIM_RATE_HZ):
    """JSBSim's CPU ms per simulated second at `rate_hz` (None: the script's own dt)."""
    with _Quiet():
        return _jsbsim_run(rate_hz)


def _jsbsim_run(rate_hz):
    fdm = jsbsim.FGFDMExec(jsbsim.get_default_root_dir())
    fdm.set_debug_level(0)
    fdm.load_script(os.path.join("scripts", "b737_runway_new.xml"))
    if rate_hz is not None:
        fdm.set_dt(1.0 / rate_hz)
    fdm.run_ic()
    t0 = time.process_time()
    while fdm.get_sim_time() < JSBSIM_SIM_S and fdm.run():
        pass
    cpu = time.process_time() - t0
    return 1000.0 * cpu / fdm.get_sim_time(), fdm.get_sim_time(), 1.0 / fdm.get_delta_t()


def ours_ms_per_sim_s(exe, repeats, rate, substeps):
    cmd = [exe, str(repeats), "--surface", "wet"]
    if rate is not None:
        cmd += ["--rate", rate]
    if substeps is not None:
        cmd += ["--substeps", substeps]
    out = subprocess.run(cmd, check=True, capture_output=True, text=True)
    s = json.loads(out.stdout)
    return s["ms_per_sim_s"], s["stop_time_s"], s["step_rate_hz"], s["wheel_substeps"], s["rigid_body_integrator"]


def main():
    exe = sys.argv[1]
    repeats = int(sys.argv[2]) if len(sys.argv) > 2 else 5
    rate = sys.argv[3] if len(sys.argv) > 3 else None
    substeps = sys.argv[4] if len(sys.argv) > 4 else None
    j = min(jsbsim_ms_per_sim_s()[0] for _ in range(repeats))
    own = [jsbsim_ms_per_sim_s(None) for _ in range(repeats)]
    j_own, own_rate = min(r[0] for r in own), own[0][2]
    o, sim_s, rate, substeps, method = ours_ms_per_sim_s(exe, repeats, rate, substeps)
    print(f"JSBSim {jsbsim.__version__} 737 runway script, {JSBSIM_RATE_HZ:.0f} Hz: {j:.3f} ms CPU per simulated s")
    if substeps == 1:
        scheme = f"{rate:.0f} Hz single-rate RK4"
    else:
        scheme = f"{rate:.0f} Hz {method.upper()} rigid body, wheels x {substeps}"
    print(f"our landing (wet, {sim_s:.1f} s, {scheme}, FDR + estimator in-process): {o:.3f} ms per simulated s")
    print(f"speed ratio (JSBSim time / ours): {j / o:.2f}")
    # Fairness, the other way: the script's own step (120 Hz) is cheaper for
    # JSBSim than the 200 Hz yardstick the issue set.
    print(
        f"at the script's own {own_rate:.0f} Hz: JSBSim {j_own:.3f} ms CPU per simulated s, "
        f"ratio {j_own / o:.2f}"
    )


if __name__ == "__main__":
    main()
