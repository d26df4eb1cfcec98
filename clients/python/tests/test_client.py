"""The Python client against a running service, as robot code would use it.

    python3 clients/python/tests/test_client.py --url http://127.0.0.1:PORT --token TOKEN

Asks for a preshape and an approach, a 3D preshape (since 0.4.11) and a 3D approach (since
0.4.12), simulates a scene, runs a small generation job and a small
training job to completion, lists the models and activates the new one, and gets a problem
for a bad request. Every answer is parsed by the generated client and also checked, as raw
JSON, against its schema in the service's own /openapi.json (JSON Schema 2020-12), so a field
the service sends but the document does not describe fails here. Exits non-zero on the first
failed check, naming it. `server/tests/python_client.rs` runs it in CI.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time

import httpx
import jsonschema

from preshape_client import AuthenticatedClient, Client
from preshape_client.api.default import (
    activate_model,
    approach,
    create_job,
    get_job,
    healthz,
    list_jobs,
    list_models,
    preshape,
    simulate,
)
from preshape_client.models import (
    ApproachAnswer3D,
    ApproachRequest,
    ApproachRequest3D,
    Desired,
    GenerateJob,
    JobState,
    JobView,
    MapKind,
    Method,
    ObjectSpec,
    PalmSpec,
    Preset,
    Preshape,
    PreshapeAnswer,
    PreshapeAnswer3D,
    PreshapeRequest,
    PreshapeRequest3D,
    Problem,
    SceneSpec,
    Simulated,
    Simulated3D,
    TrainJob,
)


def check(condition: bool, what: str) -> None:
    if not condition:
        raise SystemExit(f"FAILED: {what}")


class Schemas:
    """Validates raw answers against the components of the served document."""

    def __init__(self, document: dict):
        self.components = document["components"]

    def validate(self, name: str, body: object) -> None:
        schema = {"$ref": f"#/components/schemas/{name}", "components": self.components}
        errors = list(jsonschema.Draft202012Validator(schema).iter_errors(body))
        check(not errors, f"{name}: the answer does not match its schema: {[e.message for e in errors[:3]]}")


def square() -> ObjectSpec:
    return ObjectSpec.from_dict({"shape": "rectangle", "width": 0.2, "height": 0.2, "center": [0.5, 0.4]})


def ask_preshape(client: Client, schemas: Schemas) -> None:
    request = PreshapeRequest(
        desired=Desired(moment_z=-0.05),
        object_=square(),
        palm=PalmSpec.from_dict({"position": [0.5, 0.7], "approach_deg": -90.0}),
        preset=Preset.FAST,
    )
    r = preshape.sync_detailed(client=client, body=request)
    check(r.status_code == 200, f"preshape: status {r.status_code}: {r.content[:300]!r}")
    schemas.validate("PreshapeAnswer", json.loads(r.content))
    answer = r.parsed
    check(isinstance(answer, PreshapeAnswer), "preshape: parsed as a PreshapeAnswer")
    check(len(answer.joints_deg) == 4, "preshape: four joint angles")
    v = answer.validation
    check(v.moment_z is not None and math.isfinite(v.moment_z), "preshape: the proof's moment is finite")
    check(v.method == "grid" and v.preset == "fast", f"preshape: proven with the grid at fast, not {v.method} {v.preset}")
    check(v.preset_error.measured_against != "", "preshape: the proof says what its error was measured against")
    # The proof's own scene, simulated again, gives the same moment (contract section 8).
    again = simulate.sync_detailed(client=client, body=v.scene)
    check(again.status_code == 200, f"re-simulating the proof: status {again.status_code}")
    check(abs(again.parsed.mean_moment_z - v.moment_z) <= 1e-12 * max(1.0, abs(v.moment_z)),
          f"the proof's scene reproduces its moment: {again.parsed.mean_moment_z} against {v.moment_z}")
    print(f"preshape: joints {answer.joints_deg} deg, proven moment {v.moment_z:.4f} N m/m "
          f"(desired -0.05), {answer.search.simulator_calls} simulations")


def ask_approach(client: Client, schemas: Schemas) -> None:
    request = ApproachRequest(
        desired=Desired(moment_z=-0.05),
        object_=square(),
        preshape=Preshape(joints_deg=[55.0, -55.0, -55.0, 55.0]),
        preset=Preset.FAST,
    )
    r = approach.sync_detailed(client=client, body=request)
    check(r.status_code == 200, f"approach: status {r.status_code}: {r.content[:300]!r}")
    schemas.validate("ApproachAnswer", json.loads(r.content))
    a = r.parsed
    check(len(a.palm.position) == 2 and a.aperture > 0, "approach: a palm position and a positive aperture")
    check(a.validation.moment_z is not None and math.isfinite(a.validation.moment_z), "approach: finite proof")
    print(f"approach: palm {a.palm.position} at {a.palm.approach_deg:.1f} deg, aperture {a.aperture:.3f} m, "
          f"proven moment {a.validation.moment_z:.4f} N m/m")


def ask_preshape_3d(client: Client, schemas: Schemas) -> None:
    """A 3D question: the desired moment vector on a cube from a palm pose. Proven at the 3D
    surrogate's own 1 cm with a loose tolerance, so that the test stays short (the default
    proves at 5 mm, minutes on 2 cores)."""
    request = PreshapeRequest3D.from_dict({
        "dimension": 3,
        "desired": {"moment": [-5.65e-4, 2.5e-5, -5.73e-4]},
        # A held-out sample of the committed 3D dataset (index 731), rounded.
        "object": {"shape": "box", "size": [0.215, 0.215, 0.215], "center": [0.3, 0.2, 0.3],
                   "orientation_deg": [7.18, -1.96, -3.64]},
        "palm": {"position": [0.2873, 0.4964, 0.2937], "orientation_deg": [9.52, 2.33, -82.30]},
        "proof_spacing": 0.01,
        "refine_tolerance": 0.3,
    })
    r = preshape.sync_detailed(client=client, body=request)
    check(r.status_code == 200, f"preshape 3D: status {r.status_code}: {r.content[:300]!r}")
    schemas.validate("PreshapeAnswer3d", json.loads(r.content))
    answer = r.parsed
    check(isinstance(answer, PreshapeAnswer3D), "preshape 3D: parsed as a PreshapeAnswer3D")
    check(len(answer.fingers) == 5, "preshape 3D: five fingers")
    v = answer.validation
    check(v.spacing == 0.01 and v.method == "grid", f"preshape 3D: proven on the grid at 1 cm, not {v.method} {v.spacing}")
    again = simulate.sync_detailed(client=client, body=v.scene)
    check(again.status_code == 200, f"re-simulating the 3D proof: status {again.status_code}")
    check(isinstance(again.parsed, Simulated3D), "re-simulating the 3D proof: parsed as a 3D result")
    moment = list(again.parsed.mean_moment)
    check(moment == list(v.mean_moment), f"the 3D proof's scene reproduces its moment: {moment} against {v.mean_moment}")
    print(f"preshape 3D: {[(f.name, f.joints_deg) for f in answer.fingers]}, proven {v.mean_moment} N m, "
          f"miss {v.miss.relative_norm:.3f} and {v.miss.angle_deg:.1f} deg in {len(answer.search.proofs)} runs")


def ask_approach_3d(client: Client, schemas: Schemas) -> None:
    """The 3D approach question: where the palm starts and how far the hand opens so that a
    preshape of one distal bend gives the cube a desired moment vector. Proven at 1 cm with a
    loose tolerance, as the 3D preshape above."""
    request = ApproachRequest3D.from_dict({
        "dimension": 3,
        "desired": {"moment": [-6.5e-4, 1.9e-4, -1.7e-3]},
        # A held-out sample of the committed 3D approach dataset (index 751), rounded.
        "object": {"shape": "box", "size": [0.213, 0.213, 0.213], "center": [0.3, 0.2, 0.3],
                   "orientation_deg": [-2.05, -18.77, -0.56]},
        "preshape": {"distal_bend_deg": 35.0},
        "proof_spacing": 0.01,
        "refine_tolerance": 0.3,
    })
    r = approach.sync_detailed(client=client, body=request)
    check(r.status_code == 200, f"approach 3D: status {r.status_code}: {r.content[:300]!r}")
    schemas.validate("ApproachAnswer3d", json.loads(r.content))
    answer = r.parsed
    check(isinstance(answer, ApproachAnswer3D), "approach 3D: parsed as an ApproachAnswer3D")
    v = answer.validation
    check(list(answer.palm.position) == list(v.scene.hand.palm.position),
          "approach 3D: the answer's palm is the proof's")
    check(all(abs(abs(f.joints_deg[1]) - 35.0) < 1e-9 for f in answer.fingers),
          "approach 3D: every finger keeps the asked distal bend")
    again = simulate.sync_detailed(client=client, body=v.scene)
    check(again.status_code == 200 and isinstance(again.parsed, Simulated3D),
          f"re-simulating the 3D approach's proof: status {again.status_code}")
    check(list(again.parsed.mean_moment) == list(v.mean_moment),
          "the 3D approach's scene reproduces its moment")
    print(f"approach 3D: palm at {answer.palm.position} turned {answer.palm.orientation_deg}, aperture "
          f"{answer.aperture:.3f} m, proven {v.mean_moment} N m, miss {v.miss.relative_norm:.3f}")


def run_simulation(client: Client, schemas: Schemas) -> None:
    scene = SceneSpec.from_dict({"duration_s": 0.05, "numerics": {"method": "grid"}, "preset": "fast"})
    r = simulate.sync_detailed(client=client, body=scene)
    check(r.status_code == 200, f"simulate: status {r.status_code}: {r.content[:300]!r}")
    schemas.validate("Simulated", json.loads(r.content))
    result = r.parsed
    check(isinstance(result, Simulated), "simulate: parsed as a result")
    check(result.resolution.method == "grid" and result.resolution.spacing == 0.01,
          "simulate: the resolution that ran is reported")
    check(len(result.series.t) > 0, "simulate: a time series")
    check(math.isfinite(result.moment_z), "simulate: a finite moment")
    print(f"simulate: {result.steps} steps to t = {result.sim_time_s:.3f} s, moment {result.moment_z:.4f} N m/m")


def wait_for(client: Client, job: JobView, schemas: Schemas, limit_s: float) -> JobView:
    deadline = time.monotonic() + limit_s
    while True:
        r = get_job.sync_detailed(job.id, client=client)
        check(r.status_code == 200, f"job {job.id}: status {r.status_code}")
        schemas.validate("JobView", json.loads(r.content))
        job = r.parsed
        if job.state in (JobState.SUCCEEDED, JobState.FAILED, JobState.CANCELLED):
            return job
        check(time.monotonic() < deadline, f"job {job.id} still {job.state.value} after {limit_s} s")
        time.sleep(0.5)


def run_jobs(authed: AuthenticatedClient, schemas: Schemas) -> str:
    gen = GenerateJob(kind="generate", name="client-test-data", map_=MapKind.PRESHAPE, samples=24,
                      seed=5, method=Method.GRID, preset=Preset.FAST)
    r = create_job.sync_detailed(client=authed, body=gen)
    check(r.status_code == 202, f"generate job: status {r.status_code}: {r.content[:300]!r}")
    done = wait_for(authed, r.parsed, schemas, 600)
    check(done.state == JobState.SUCCEEDED, f"generate job ended {done.state.value}: {done.message}")
    check(done.progress.done == done.progress.total == 24, f"generate job: {done.progress.done} of 24 samples")
    print(f"generate: job {done.id} made 24 samples")

    train = TrainJob(kind="train", name="client-test-model", dataset="client-test-data", max_epochs=3, hidden=[8])
    r = create_job.sync_detailed(client=authed, body=train)
    check(r.status_code == 202, f"train job: status {r.status_code}: {r.content[:300]!r}")
    done = wait_for(authed, r.parsed, schemas, 600)
    check(done.state == JobState.SUCCEEDED, f"train job ended {done.state.value}: {done.message}")
    print(f"train: job {done.id} trained client-test-model")

    r = list_jobs.sync_detailed(client=authed)
    schemas.validate("JobList", json.loads(r.content))
    check(len(r.parsed.jobs) == 2, f"two jobs listed, not {len(r.parsed.jobs)}")
    check(isinstance(r.parsed.jobs[0].params, GenerateJob), "the first job's params parse as a GenerateJob")
    return "client-test-model"


def models_and_activation(url: str, client: Client, authed: AuthenticatedClient, name: str, schemas: Schemas) -> None:
    r = list_models.sync_detailed(client=client)
    check(r.status_code == 200, f"models: status {r.status_code}")
    schemas.validate("ModelList", json.loads(r.content))
    names = {m.name: m for m in r.parsed.models}
    check(name in names and not names[name].active, f"{name} is registered and not active")
    r = activate_model.sync_detailed(name, client=authed)
    check(r.status_code == 200, f"activate: status {r.status_code}: {r.content[:300]!r}")
    schemas.validate("Activated", json.loads(r.content))
    check(r.parsed.active and r.parsed.map_ == "preshape", "activated as the preshape model")
    after = {m.name: m for m in list_models.sync_detailed(client=client).parsed.models}
    check(after[name].active, f"{name} is now active")
    # Without the token the same call is refused.
    r = activate_model.sync_detailed(name, client=AuthenticatedClient(base_url=url, token="wrong"))
    check(r.status_code == 401, f"activation with a wrong token: status {r.status_code}")
    print(f"models: {len(after)} registered, {name} activated")


def bad_request(client: Client, schemas: Schemas) -> None:
    request = PreshapeRequest(
        desired=Desired(moment_z=1.0e6),
        object_=square(),
        palm=PalmSpec.from_dict({"position": [0.5, 0.7], "approach_deg": -90.0}),
    )
    r = preshape.sync_detailed(client=client, body=request)
    check(r.status_code == 422, f"a desired moment of 1e6: status {r.status_code}")
    check(r.headers["content-type"].startswith("application/problem+json"), "a problem+json body")
    schemas.validate("Problem", json.loads(r.content))
    check(isinstance(r.parsed, Problem) and r.parsed.field == "desired.moment_z",
          f"the problem names desired.moment_z: {r.content[:300]!r}")
    print(f"bad request: 422 naming {r.parsed.field}: {r.parsed.detail}")


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--url", required=True)
    p.add_argument("--token", required=True)
    a = p.parse_args()
    timeout = httpx.Timeout(300.0)
    client = Client(base_url=a.url, timeout=timeout, raise_on_unexpected_status=True)
    authed = AuthenticatedClient(base_url=a.url, token=a.token, timeout=timeout, raise_on_unexpected_status=True)
    check(healthz.sync(client=client).status == "ok", "healthz says ok")
    schemas = Schemas(httpx.get(f"{a.url}/openapi.json", timeout=30).json())
    ask_preshape(client, schemas)
    ask_approach(client, schemas)
    ask_preshape_3d(client, schemas)
    ask_approach_3d(client, schemas)
    run_simulation(client, schemas)
    name = run_jobs(authed, schemas)
    models_and_activation(a.url, client, authed, name, schemas)
    bad_request(client, schemas)
    print("client test passed")


if __name__ == "__main__":
    sys.exit(main())
