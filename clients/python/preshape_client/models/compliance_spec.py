from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

T = TypeVar("T", bound="ComplianceSpec")


@_attrs_define
class ComplianceSpec:
    """A damped spring network (section 4.3.8). On the object every spring of its surface network has this stiffness and
    damping; on the hand they are the fingertip's lateral stiffness and damping, a torsion spring `k L^2` at each distal
    joint.

        Attributes:
            damping (float): Spring damping (N*s/m per metre of depth), at least 0.
            stiffness (float): Spring stiffness (N/m per metre of depth), positive, at most `MAX_STIFFNESS`.
    """

    damping: float
    stiffness: float

    def to_dict(self) -> dict[str, Any]:
        damping = self.damping

        stiffness = self.stiffness

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "damping": damping,
                "stiffness": stiffness,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        damping = d.pop("damping")

        stiffness = d.pop("stiffness")

        compliance_spec = cls(
            damping=damping,
            stiffness=stiffness,
        )

        return compliance_spec
