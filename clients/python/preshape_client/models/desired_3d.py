from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

T = TypeVar("T", bound="Desired3D")


@_attrs_define
class Desired3D:
    """
    Attributes:
        moment (list[float]): The desired mean moment vector on the cube about its centre (N m), over the approach;
            finite, its norm between 1e-6 and 1.
    """

    moment: list[float]

    def to_dict(self) -> dict[str, Any]:
        moment = self.moment

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "moment": moment,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        moment = cast(list[float], d.pop("moment"))

        desired_3d = cls(
            moment=moment,
        )

        return desired_3d
