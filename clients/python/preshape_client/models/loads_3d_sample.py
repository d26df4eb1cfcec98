from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="Loads3DSample")


@_attrs_define
class Loads3DSample:
    """The loads on the object over one step: the immersed-boundary forcing's (of record) and the surface integral's (the
    cross-check).

        Attributes:
            force (list[float]):
            moment (list[float]):
            surface_force (list[float]):
            surface_moment (list[float]):
            time_s (float):
    """

    force: list[float]
    moment: list[float]
    surface_force: list[float]
    surface_moment: list[float]
    time_s: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        force = self.force

        moment = self.moment

        surface_force = self.surface_force

        surface_moment = self.surface_moment

        time_s = self.time_s

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "force": force,
                "moment": moment,
                "surface_force": surface_force,
                "surface_moment": surface_moment,
                "time_s": time_s,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        force = cast(list[float], d.pop("force"))

        moment = cast(list[float], d.pop("moment"))

        surface_force = cast(list[float], d.pop("surface_force"))

        surface_moment = cast(list[float], d.pop("surface_moment"))

        time_s = d.pop("time_s")

        loads_3d_sample = cls(
            force=force,
            moment=moment,
            surface_force=surface_force,
            surface_moment=surface_moment,
            time_s=time_s,
        )

        loads_3d_sample.additional_properties = d
        return loads_3d_sample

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
