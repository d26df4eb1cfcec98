from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="HandGeometry")


@_attrs_define
class HandGeometry:
    """The hand a request is for; refused unless it is the hand the model was trained for.

    Attributes:
        links (list[float]):
        thickness (float):
        joint_speeds_rad_s (list[float] | None | Unset):
    """

    links: list[float]
    thickness: float
    joint_speeds_rad_s: list[float] | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        links = self.links

        thickness = self.thickness

        joint_speeds_rad_s: list[float] | None | Unset
        if isinstance(self.joint_speeds_rad_s, Unset):
            joint_speeds_rad_s = UNSET
        elif isinstance(self.joint_speeds_rad_s, list):
            joint_speeds_rad_s = self.joint_speeds_rad_s

        else:
            joint_speeds_rad_s = self.joint_speeds_rad_s

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "links": links,
                "thickness": thickness,
            }
        )
        if joint_speeds_rad_s is not UNSET:
            field_dict["joint_speeds_rad_s"] = joint_speeds_rad_s

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        links = cast(list[float], d.pop("links"))

        thickness = d.pop("thickness")

        def _parse_joint_speeds_rad_s(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                joint_speeds_rad_s_type_0 = cast(list[float], data)

                return joint_speeds_rad_s_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        joint_speeds_rad_s = _parse_joint_speeds_rad_s(d.pop("joint_speeds_rad_s", UNSET))

        hand_geometry = cls(
            links=links,
            thickness=thickness,
            joint_speeds_rad_s=joint_speeds_rad_s,
        )

        return hand_geometry
