from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.preset_error import PresetError


T = TypeVar("T", bound="Resolution")


@_attrs_define
class Resolution:
    """How the run was discretised.

    Attributes:
        cfl (float):
        kernel (str): The SPH kernel as scenes name it (`wendland_c2`), or `bdim` for the grid's immersed boundary.
        method (str): The method that ran: `sph` or `grid`.
        moment_window_s (float): Length of the end-of-run averaging window actually used (s).
        smoothing_length (float): Smoothing length h (m).
        spacing (float): Particle spacing (m).
        method_reason (str | Unset): Why that method ran (since 0.4.0): named by the scene, or what `auto` saw in it.
            Default: ''.
        preset (None | str | Unset):
        preset_error (None | PresetError | Unset): For a run that names a preset: the relative error that preset's
            moments carried in the committed accuracy study.
    """

    cfl: float
    kernel: str
    method: str
    moment_window_s: float
    smoothing_length: float
    spacing: float
    method_reason: str | Unset = ""
    preset: None | str | Unset = UNSET
    preset_error: None | PresetError | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.preset_error import PresetError  # noqa: PLC0415

        cfl = self.cfl

        kernel = self.kernel

        method = self.method

        moment_window_s = self.moment_window_s

        smoothing_length = self.smoothing_length

        spacing = self.spacing

        method_reason = self.method_reason

        preset: None | str | Unset
        if isinstance(self.preset, Unset):
            preset = UNSET
        else:
            preset = self.preset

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
                "kernel": kernel,
                "method": method,
                "moment_window_s": moment_window_s,
                "smoothing_length": smoothing_length,
                "spacing": spacing,
            }
        )
        if method_reason is not UNSET:
            field_dict["method_reason"] = method_reason
        if preset is not UNSET:
            field_dict["preset"] = preset
        if preset_error is not UNSET:
            field_dict["preset_error"] = preset_error

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.preset_error import PresetError  # noqa: PLC0415

        d = dict(src_dict)
        cfl = d.pop("cfl")

        kernel = d.pop("kernel")

        method = d.pop("method")

        moment_window_s = d.pop("moment_window_s")

        smoothing_length = d.pop("smoothing_length")

        spacing = d.pop("spacing")

        method_reason = d.pop("method_reason", UNSET)

        def _parse_preset(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        preset = _parse_preset(d.pop("preset", UNSET))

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

        resolution = cls(
            cfl=cfl,
            kernel=kernel,
            method=method,
            moment_window_s=moment_window_s,
            smoothing_length=smoothing_length,
            spacing=spacing,
            method_reason=method_reason,
            preset=preset,
            preset_error=preset_error,
        )

        resolution.additional_properties = d
        return resolution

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
