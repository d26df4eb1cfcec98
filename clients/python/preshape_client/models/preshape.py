from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

T = TypeVar("T", bound="Preshape")


@_attrs_define
class Preshape:
    """
    Attributes:
        joints_deg (list[float]):
    """

    joints_deg: list[float]

    def to_dict(self) -> dict[str, Any]:
        joints_deg = self.joints_deg

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "joints_deg": joints_deg,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        joints_deg = cast(list[float], d.pop("joints_deg"))

        preshape = cls(
            joints_deg=joints_deg,
        )

        return preshape
