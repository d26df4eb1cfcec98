from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.immersion import Immersion
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.miss_3d import Miss3D
    from ..models.preset_error import PresetError
    from ..models.scene_3d_spec import Scene3DSpec


T = TypeVar("T", bound="Validation3D")


@_attrs_define
class Validation3D:
    """The 3D proof of an answer.

    Attributes:
        cfl (float):
        immersion (Immersion): How the solids' velocity is blended into the fluid's. `zeroth_order`: `u = V + mu0
            (u_fluid - V)` (Weymouth & Yue 2011).; `first_order`: With the first moment's term `mu1 n . grad (u_fluid - V)`
            (Maertens & Weymouth 2015).
        mean_moment (list[float]): The simulated mean moment vector over the approach (N m), the surrogate's target.
        method (str):
        miss (Miss3D): How far a moment vector lies from the desired one.
        scene (Scene3DSpec): A whole 3D scene file.
        spacing (float): The cell (m) and CFL number the proof ran at.
        wall_time_s (float):
        contact_time_s (float | None | Unset):
        end_reason (None | str | Unset):
        preset_error (None | PresetError | Unset): How far a 3D grid run at that cell was from the converged value in
            the committed 3D accuracy study (contract section 3a); `None` at a cell the study did not run.
    """

    cfl: float
    immersion: Immersion
    mean_moment: list[float]
    method: str
    miss: Miss3D
    scene: Scene3DSpec
    spacing: float
    wall_time_s: float
    contact_time_s: float | None | Unset = UNSET
    end_reason: None | str | Unset = UNSET
    preset_error: None | PresetError | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.preset_error import PresetError  # noqa: PLC0415

        cfl = self.cfl

        immersion = self.immersion.value

        mean_moment = self.mean_moment

        method = self.method

        miss = self.miss.to_dict()

        scene = self.scene.to_dict()

        spacing = self.spacing

        wall_time_s = self.wall_time_s

        contact_time_s: float | None | Unset
        if isinstance(self.contact_time_s, Unset):
            contact_time_s = UNSET
        else:
            contact_time_s = self.contact_time_s

        end_reason: None | str | Unset
        if isinstance(self.end_reason, Unset):
            end_reason = UNSET
        else:
            end_reason = self.end_reason

        preset_error: dict[str, Any] | None | Unset
        if isinstance(self.preset_error, Unset):
            preset_error = UNSET
        elif isinstance(self.preset_error, PresetError):
            preset_error = self.preset_error.to_dict()
        else:
            preset_error = self.preset_error

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "cfl": cfl,
                "immersion": immersion,
                "mean_moment": mean_moment,
                "method": method,
                "miss": miss,
                "scene": scene,
                "spacing": spacing,
                "wall_time_s": wall_time_s,
            }
        )
        if contact_time_s is not UNSET:
            field_dict["contact_time_s"] = contact_time_s
        if end_reason is not UNSET:
            field_dict["end_reason"] = end_reason
        if preset_error is not UNSET:
            field_dict["preset_error"] = preset_error

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.miss_3d import Miss3D  # noqa: PLC0415
        from ..models.preset_error import PresetError  # noqa: PLC0415
        from ..models.scene_3d_spec import Scene3DSpec  # noqa: PLC0415

        d = dict(src_dict)
        cfl = d.pop("cfl")

        immersion = Immersion(d.pop("immersion"))

        mean_moment = cast(list[float], d.pop("mean_moment"))

        method = d.pop("method")

        miss = Miss3D.from_dict(d.pop("miss"))

        scene = Scene3DSpec.from_dict(d.pop("scene"))

        spacing = d.pop("spacing")

        wall_time_s = d.pop("wall_time_s")

        def _parse_contact_time_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        contact_time_s = _parse_contact_time_s(d.pop("contact_time_s", UNSET))

        def _parse_end_reason(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        end_reason = _parse_end_reason(d.pop("end_reason", UNSET))

        def _parse_preset_error(data: object) -> None | PresetError | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                preset_error_type_0 = PresetError.from_dict(data)

                return preset_error_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | PresetError | Unset, data)

        preset_error = _parse_preset_error(d.pop("preset_error", UNSET))

        validation_3d = cls(
            cfl=cfl,
            immersion=immersion,
            mean_moment=mean_moment,
            method=method,
            miss=miss,
            scene=scene,
            spacing=spacing,
            wall_time_s=wall_time_s,
            contact_time_s=contact_time_s,
            end_reason=end_reason,
            preset_error=preset_error,
        )

        validation_3d.additional_properties = d
        return validation_3d

    @property
    def additional_keys(self) -> list[str]:
        return list(self.additional_properties.keys())

    def __getitem__(self, key: str) -> Any:
        return self.additional_properties[key]

    def __setitem__(self, key: str, value: Any) -> None:
        self.additional_properties[key] = value

    def __delitem__(self, key: str) -> None:
        del self.additional_properties[key]

    def __contains__(self, key: str) -> bool:
        return key in self.additional_properties
