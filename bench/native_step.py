"""Native MuJoCo (PyPI `mujoco`, same version as the npm package) on the same MJCF: mj_step timing.

Usage: native_step.py <scene.xml> <steps>; prints one JSON object. Mirrors benchBarePhysics in step-bench.ts:
reset to the 'guard' keyframe (which sets ctrl), no applied wrenches, step and time each step.
"""
import json
import sys
import time

import mujoco


def main() -> None:
    path, steps = sys.argv[1], int(sys.argv[2])
    model = mujoco.MjModel.from_xml_path(path)
    data = mujoco.MjData(model)
    key = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_KEY, "guard")
    mujoco.mj_resetDataKeyframe(model, data, key)
    mujoco.mj_forward(model, data)
    times = []
    for _ in range(steps):
        t0 = time.perf_counter()
        mujoco.mj_step(model, data)
        times.append((time.perf_counter() - t0) * 1e6)
    times.sort()
    print(json.dumps({
        "mujoco": mujoco.__version__,
        "meanUs": sum(times) / len(times),
        "medianUs": times[len(times) // 2],
        "p99Us": times[min(len(times) - 1, int(0.99 * len(times)))],
    }))


if __name__ == "__main__":
    main()
