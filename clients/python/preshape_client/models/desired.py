from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

T = TypeVar("T", bound="Desired")


@_attrs_define
class Desired:
    """
    Attributes:
        moment_z (float): The desired moment (N m per metre): the model's target quantity, the mean moment over the
            approach; finite and within +-100.
    """

    moment_z: float

    def to_dict(self) -> dict[str, Any]:
        moment_z = self.moment_z

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "moment_z": moment_z,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        moment_z = d.pop("moment_z")

        desired = cls(
            moment_z=moment_z,
        )

        return desired
