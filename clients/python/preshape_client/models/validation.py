from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.preset_error import PresetError
    from ..models.scene_spec import SceneSpec


T = TypeVar("T", bound="Validation")


@_attrs_define
class Validation:
    """The re-simulation of an answer.

    Attributes:
        cfl (float):
        method (str): The fluid method of the proof (the model's training samples' method).
        preset (str): The preset the answer was searched and refined at; the proof ran at it unless the request asked
            for `correct_spacing` (then at `spacing` and `cfl`, and `preset_error` is that cell's).
        preset_error (PresetError): The error a preset carried in its method's committed study.
        quantity (str): Which simulated quantity `moment_z` and the desired moment are.
        scene (SceneSpec): A whole scene file.
        spacing (float): The cell size (m) and CFL number the proof ran at (since 0.4.5): the preset's, or the
            correction's finer cell.
        wall_time_s (float):
        abs_error (float | None | Unset):
        contact_time_s (float | None | Unset):
        direction_agrees (bool | None | Unset):
        end_reason (None | str | Unset):
        end_window_moment_z (float | None | Unset): The result's end-window moment, for reference.
        moment_z (float | None | Unset): The re-simulated value of the model's target quantity (`quantity`); `None` when
            the answer could not be simulated (see `note`).
        note (None | str | Unset):
        rel_error (float | None | Unset):
    """

    cfl: float
    method: str
    preset: str
    preset_error: PresetError
    quantity: str
    scene: SceneSpec
    spacing: float
    wall_time_s: float
    abs_error: float | None | Unset = UNSET
    contact_time_s: float | None | Unset = UNSET
    direction_agrees: bool | None | Unset = UNSET
    end_reason: None | str | Unset = UNSET
    end_window_moment_z: float | None | Unset = UNSET
    moment_z: float | None | Unset = UNSET
    note: None | str | Unset = UNSET
    rel_error: float | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        cfl = self.cfl

        method = self.method

        preset = self.preset

        preset_error = self.preset_error.to_dict()

        quantity = self.quantity

        scene = self.scene.to_dict()

        spacing = self.spacing

        wall_time_s = self.wall_time_s

        abs_error: float | None | Unset
        if isinstance(self.abs_error, Unset):
            abs_error = UNSET
        else:
            abs_error = self.abs_error

        contact_time_s: float | None | Unset
        if isinstance(self.contact_time_s, Unset):
            contact_time_s = UNSET
        else:
            contact_time_s = self.contact_time_s

        direction_agrees: bool | None | Unset
        if isinstance(self.direction_agrees, Unset):
            direction_agrees = UNSET
        else:
            direction_agrees = self.direction_agrees

        end_reason: None | str | Unset
        if isinstance(self.end_reason, Unset):
            end_reason = UNSET
        else:
            end_reason = self.end_reason

        end_window_moment_z: float | None | Unset
        if isinstance(self.end_window_moment_z, Unset):
            end_window_moment_z = UNSET
        else:
            end_window_moment_z = self.end_window_moment_z

        moment_z: float | None | Unset
        if isinstance(self.moment_z, Unset):
            moment_z = UNSET
        else:
            moment_z = self.moment_z

        note: None | str | Unset
        if isinstance(self.note, Unset):
            note = UNSET
        else:
            note = self.note

        rel_error: float | None | Unset
        if isinstance(self.rel_error, Unset):
            rel_error = UNSET
        else:
            rel_error = self.rel_error

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "cfl": cfl,
                "method": method,
                "preset": preset,
                "preset_error": preset_error,
                "quantity": quantity,
                "scene": scene,
                "spacing": spacing,
                "wall_time_s": wall_time_s,
            }
        )
        if abs_error is not UNSET:
            field_dict["abs_error"] = abs_error
        if contact_time_s is not UNSET:
            field_dict["contact_time_s"] = contact_time_s
        if direction_agrees is not UNSET:
            field_dict["direction_agrees"] = direction_agrees
        if end_reason is not UNSET:
            field_dict["end_reason"] = end_reason
        if end_window_moment_z is not UNSET:
            field_dict["end_window_moment_z"] = end_window_moment_z
        if moment_z is not UNSET:
            field_dict["moment_z"] = moment_z
        if note is not UNSET:
            field_dict["note"] = note
        if rel_error is not UNSET:
            field_dict["rel_error"] = rel_error

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.preset_error import PresetError  # noqa: PLC0415
        from ..models.scene_spec import SceneSpec  # noqa: PLC0415

        d = dict(src_dict)
        cfl = d.pop("cfl")

        method = d.pop("method")

        preset = d.pop("preset")

        preset_error = PresetError.from_dict(d.pop("preset_error"))

        quantity = d.pop("quantity")

        scene = SceneSpec.from_dict(d.pop("scene"))

        spacing = d.pop("spacing")

        wall_time_s = d.pop("wall_time_s")

        def _parse_abs_error(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        abs_error = _parse_abs_error(d.pop("abs_error", UNSET))

        def _parse_contact_time_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        contact_time_s = _parse_contact_time_s(d.pop("contact_time_s", UNSET))

        def _parse_direction_agrees(data: object) -> bool | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(bool | None | Unset, data)

        direction_agrees = _parse_direction_agrees(d.pop("direction_agrees", UNSET))

        def _parse_end_reason(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        end_reason = _parse_end_reason(d.pop("end_reason", UNSET))

        def _parse_end_window_moment_z(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        end_window_moment_z = _parse_end_window_moment_z(d.pop("end_window_moment_z", UNSET))

        def _parse_moment_z(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        moment_z = _parse_moment_z(d.pop("moment_z", UNSET))

        def _parse_note(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        note = _parse_note(d.pop("note", UNSET))

        def _parse_rel_error(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        rel_error = _parse_rel_error(d.pop("rel_error", UNSET))

        validation = cls(
            cfl=cfl,
            method=method,
            preset=preset,
            preset_error=preset_error,
            quantity=quantity,
            scene=scene,
            spacing=spacing,
            wall_time_s=wall_time_s,
            abs_error=abs_error,
            contact_time_s=contact_time_s,
            direction_agrees=direction_agrees,
            end_reason=end_reason,
            end_window_moment_z=end_window_moment_z,
            moment_z=moment_z,
            note=note,
            rel_error=rel_error,
        )

        validation.additional_properties = d
        return validation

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
