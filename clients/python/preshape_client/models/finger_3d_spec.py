from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="Finger3DSpec")


@_attrs_define
class Finger3DSpec:
    """One finger: two links from a base on the palm, both joints turning about the normal of the finger's plane, like one
    finger of the 2D hand inside its plane.

        Attributes:
            base (list[float]): The base joint in the palm's frame (m): `[0, y, z]` puts it on the wrist's plane, `y` its
                side (positive: the fingers' side, negative: the thumb's), `z` its place along the row.
            joints_deg (list[float]): `[proximal, distal]` (degrees): the proximal link from the approach direction towards
                the finger's own side in its plane (so positive opens the finger outwards), the distal from the proximal, as one
                finger of the 2D hand.
            links (list[float]): Proximal and distal link lengths (m).
            name (str): A name unique in the hand (`index`, `thumb`, ..), for the results' per-finger loads.
            thickness (float): The links' thickness (m), in the finger's plane and across it.
            joint_speeds_rad_s (list[float] | Unset): Joint speeds after the start ramp (rad/s), default [0, 0]; negative
                closes a finger towards the palm's middle.
            plane_deg (float | Unset): The turn of the finger's plane about the palm's x axis (degrees), default 0: the
                plane holds the palm's x and y axes, so the finger closes across the palm. Default: 0.0.
    """

    base: list[float]
    joints_deg: list[float]
    links: list[float]
    name: str
    thickness: float
    joint_speeds_rad_s: list[float] | Unset = UNSET
    plane_deg: float | Unset = 0.0

    def to_dict(self) -> dict[str, Any]:
        base = self.base

        joints_deg = self.joints_deg

        links = self.links

        name = self.name

        thickness = self.thickness

        joint_speeds_rad_s: list[float] | Unset = UNSET
        if not isinstance(self.joint_speeds_rad_s, Unset):
            joint_speeds_rad_s = self.joint_speeds_rad_s

        plane_deg = self.plane_deg

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "base": base,
                "joints_deg": joints_deg,
                "links": links,
                "name": name,
                "thickness": thickness,
            }
        )
        if joint_speeds_rad_s is not UNSET:
            field_dict["joint_speeds_rad_s"] = joint_speeds_rad_s
        if plane_deg is not UNSET:
            field_dict["plane_deg"] = plane_deg

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        base = cast(list[float], d.pop("base"))

        joints_deg = cast(list[float], d.pop("joints_deg"))

        links = cast(list[float], d.pop("links"))

        name = d.pop("name")

        thickness = d.pop("thickness")

        joint_speeds_rad_s = cast(list[float], d.pop("joint_speeds_rad_s", UNSET))

        plane_deg = d.pop("plane_deg", UNSET)

        finger_3d_spec = cls(
            base=base,
            joints_deg=joints_deg,
            links=links,
            name=name,
            thickness=thickness,
            joint_speeds_rad_s=joint_speeds_rad_s,
            plane_deg=plane_deg,
        )

        return finger_3d_spec
