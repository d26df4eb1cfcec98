from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Literal, TypeVar, cast

from attrs import define as _attrs_define

from ..models.map_kind import MapKind
from ..models.method import Method
from ..models.preset import Preset
from ..types import UNSET, Unset

T = TypeVar("T", bound="GenerateJob")


@_attrs_define
class GenerateJob:
    """Generates a dataset of `samples` scenes of `map`'s design (`seed`), simulated with `method` at `preset`, into the
    data directory's `datasets/NAME`.

        Attributes:
            kind (Literal['generate']):
            map_ (MapKind): Which inverse map a dataset serves (thesis section 5.1). `preshape`: Case 1: desired moment,
                object and palm pose -> the four joint angles.; `approach`: Case 2: desired moment, object and a given preshape
                -> palm position, approach angle and aperture.
            name (str): The dataset's name: letters, digits, `.`, `_` and `-`, starting with a letter or digit.
            samples (int):
            method (Method | Unset): The fluid method of a run (`numerics.method`).

                A scene that names none asks for `auto` (since 0.4.0; until 0.3.6 it ran SPH): the grid unless it needs what
                only SPH carries (`SceneSpec::resolved_method`). A checked scene, a result, a dataset and a model always name
                `sph` or `grid`. `Default` is `Sph`, what a dataset manifest or a checkpoint that names no method was made with
                (before the grid). `sph`: Weakly compressible SPH, fingers and object as "solidified fluid" particles.; `grid`:
                Incompressible Navier-Stokes on a staggered grid with the solids immersed (BDIM).; `auto`: The scene's default:
                the grid unless the scene has a free surface, a compliant object or flexible fingers (or fingers thinner than
                two of the grid's cells), which SPH.
            preset (Preset | Unset): Resolution presets: accuracy traded for time (contract section 4), one ladder per
                method.
            seed (int | Unset):  Default: 0.
    """

    kind: Literal["generate"]
    map_: MapKind
    name: str
    samples: int
    method: Method | Unset = UNSET
    preset: Preset | Unset = UNSET
    seed: int | Unset = 0

    def to_dict(self) -> dict[str, Any]:
        kind = self.kind

        map_ = self.map_.value

        name = self.name

        samples = self.samples

        method: str | Unset = UNSET
        if not isinstance(self.method, Unset):
            method = self.method.value

        preset: str | Unset = UNSET
        if not isinstance(self.preset, Unset):
            preset = self.preset.value

        seed = self.seed

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "kind": kind,
                "map": map_,
                "name": name,
                "samples": samples,
            }
        )
        if method is not UNSET:
            field_dict["method"] = method
        if preset is not UNSET:
            field_dict["preset"] = preset
        if seed is not UNSET:
            field_dict["seed"] = seed

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        kind = cast(Literal["generate"], d.pop("kind"))
        if kind != "generate":
            raise ValueError(f"kind must match const 'generate', got '{kind}'")

        map_ = MapKind(d.pop("map"))

        name = d.pop("name")

        samples = d.pop("samples")

        _method = d.pop("method", UNSET)
        method: Method | Unset
        if isinstance(_method, Unset):
            method = UNSET
        else:
            method = Method(_method)

        _preset = d.pop("preset", UNSET)
        preset: Preset | Unset
        if isinstance(_preset, Unset):
            preset = UNSET
        else:
            preset = Preset(_preset)

        seed = d.pop("seed", UNSET)

        generate_job = cls(
            kind=kind,
            map_=map_,
            name=name,
            samples=samples,
            method=method,
            preset=preset,
            seed=seed,
        )

        return generate_job
