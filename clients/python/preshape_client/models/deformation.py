from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

T = TypeVar("T", bound="Deformation")


@_attrs_define
class Deformation:
    """The largest deformation over the run of whatever is compliant.

    Attributes:
        max_m (float): The largest of the ones below (m).
        fingertip_max_deg (float | None | Unset):
        fingertip_max_m (float | None | Unset): Largest fingertip deflection, `|phi| L` (m), and its angle (deg).
        object_max_m (float | None | Unset): Largest displacement of an object surface particle from rest (m).
    """

    max_m: float
    fingertip_max_deg: float | None | Unset = UNSET
    fingertip_max_m: float | None | Unset = UNSET
    object_max_m: float | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        max_m = self.max_m

        fingertip_max_deg: float | None | Unset
        if isinstance(self.fingertip_max_deg, Unset):
            fingertip_max_deg = UNSET
        else:
            fingertip_max_deg = self.fingertip_max_deg

        fingertip_max_m: float | None | Unset
        if isinstance(self.fingertip_max_m, Unset):
            fingertip_max_m = UNSET
        else:
            fingertip_max_m = self.fingertip_max_m

        object_max_m: float | None | Unset
        if isinstance(self.object_max_m, Unset):
            object_max_m = UNSET
        else:
            object_max_m = self.object_max_m

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "max_m": max_m,
            }
        )
        if fingertip_max_deg is not UNSET:
            field_dict["fingertip_max_deg"] = fingertip_max_deg
        if fingertip_max_m is not UNSET:
            field_dict["fingertip_max_m"] = fingertip_max_m
        if object_max_m is not UNSET:
            field_dict["object_max_m"] = object_max_m

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        max_m = d.pop("max_m")

        def _parse_fingertip_max_deg(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        fingertip_max_deg = _parse_fingertip_max_deg(d.pop("fingertip_max_deg", UNSET))

        def _parse_fingertip_max_m(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        fingertip_max_m = _parse_fingertip_max_m(d.pop("fingertip_max_m", UNSET))

        def _parse_object_max_m(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        object_max_m = _parse_object_max_m(d.pop("object_max_m", UNSET))

        deformation = cls(
            max_m=max_m,
            fingertip_max_deg=fingertip_max_deg,
            fingertip_max_m=fingertip_max_m,
            object_max_m=object_max_m,
        )

        deformation.additional_properties = d
        return deformation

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
