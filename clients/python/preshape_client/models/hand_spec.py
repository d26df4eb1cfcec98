from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.compliance_spec import ComplianceSpec
    from ..models.palm_spec import PalmSpec


T = TypeVar("T", bound="HandSpec")


@_attrs_define
class HandSpec:
    """The two-finger, two-link planar hand (thesis figure 4.2b).

    Attributes:
        compliance (ComplianceSpec | None | Unset): Flexible distal links; default none (rigid).
        joint_speeds_rad_s (list[float] | Unset): Joint speeds (rad/s), default [-0.4, 0, 0.4, 0]: both base joints
            close at 0.4 rad/s.
        joints_deg (list[float] | Unset): `[t1, t2, t3, t4]` (degrees): left base from the approach direction, left
            distal from the left proximal link, then the same for the right finger; default [55, -55, -55, 55].
        links (list[float] | Unset): Proximal and distal link lengths (m), default [0.14, 0.12].
        palm (PalmSpec | Unset): The palm: its wrist point, where it points and how fast it moves that way.
        start_ramp_s (float | Unset): Time over which the joint and palm speeds rise smoothly from rest (s), default
            0.05. Real joints accelerate in finite time; 0 starts impulsively (see docs/scenes.md). Default: 0.05.
        thickness (float | Unset): Finger thickness (m), default 0.03. Default: 0.03.
    """

    compliance: ComplianceSpec | None | Unset = UNSET
    joint_speeds_rad_s: list[float] | Unset = UNSET
    joints_deg: list[float] | Unset = UNSET
    links: list[float] | Unset = UNSET
    palm: PalmSpec | Unset = UNSET
    start_ramp_s: float | Unset = 0.05
    thickness: float | Unset = 0.03

    def to_dict(self) -> dict[str, Any]:
        from ..models.compliance_spec import ComplianceSpec  # noqa: PLC0415

        compliance: dict[str, Any] | None | Unset
        if isinstance(self.compliance, Unset):
            compliance = UNSET
        elif isinstance(self.compliance, ComplianceSpec):
            compliance = self.compliance.to_dict()
        else:
            compliance = self.compliance

        joint_speeds_rad_s: list[float] | Unset = UNSET
        if not isinstance(self.joint_speeds_rad_s, Unset):
            joint_speeds_rad_s = self.joint_speeds_rad_s

        joints_deg: list[float] | Unset = UNSET
        if not isinstance(self.joints_deg, Unset):
            joints_deg = self.joints_deg

        links: list[float] | Unset = UNSET
        if not isinstance(self.links, Unset):
            links = self.links

        palm: dict[str, Any] | Unset = UNSET
        if not isinstance(self.palm, Unset):
            palm = self.palm.to_dict()

        start_ramp_s = self.start_ramp_s

        thickness = self.thickness

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if compliance is not UNSET:
            field_dict["compliance"] = compliance
        if joint_speeds_rad_s is not UNSET:
            field_dict["joint_speeds_rad_s"] = joint_speeds_rad_s
        if joints_deg is not UNSET:
            field_dict["joints_deg"] = joints_deg
        if links is not UNSET:
            field_dict["links"] = links
        if palm is not UNSET:
            field_dict["palm"] = palm
        if start_ramp_s is not UNSET:
            field_dict["start_ramp_s"] = start_ramp_s
        if thickness is not UNSET:
            field_dict["thickness"] = thickness

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.compliance_spec import ComplianceSpec  # noqa: PLC0415
        from ..models.palm_spec import PalmSpec  # noqa: PLC0415

        d = dict(src_dict)

        def _parse_compliance(data: object) -> ComplianceSpec | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                compliance_type_0 = ComplianceSpec.from_dict(data)

                return compliance_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(ComplianceSpec | None | Unset, data)

        compliance = _parse_compliance(d.pop("compliance", UNSET))

        joint_speeds_rad_s = cast(list[float], d.pop("joint_speeds_rad_s", UNSET))

        joints_deg = cast(list[float], d.pop("joints_deg", UNSET))

        links = cast(list[float], d.pop("links", UNSET))

        _palm = d.pop("palm", UNSET)
        palm: PalmSpec | Unset
        if isinstance(_palm, Unset):
            palm = UNSET
        else:
            palm = PalmSpec.from_dict(_palm)

        start_ramp_s = d.pop("start_ramp_s", UNSET)

        thickness = d.pop("thickness", UNSET)

        hand_spec = cls(
            compliance=compliance,
            joint_speeds_rad_s=joint_speeds_rad_s,
            joints_deg=joints_deg,
            links=links,
            palm=palm,
            start_ramp_s=start_ramp_s,
            thickness=thickness,
        )

        return hand_spec
