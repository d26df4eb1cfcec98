from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

T = TypeVar("T", bound="Preshape3DFamily")


@_attrs_define
class Preshape3DFamily:
    """The preshape an approach question closes: one of the approach map's families.

    Attributes:
        distal_bend_deg (float): Every finger's distal bend (degrees, 0-90): the approach map's families are 35, 45, 55
            and 65; another angle between them is the surrogate's interpolation, outside them its extrapolation
            (`extrapolated` names it).
    """

    distal_bend_deg: float

    def to_dict(self) -> dict[str, Any]:
        distal_bend_deg = self.distal_bend_deg

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "distal_bend_deg": distal_bend_deg,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        distal_bend_deg = d.pop("distal_bend_deg")

        preshape_3d_family = cls(
            distal_bend_deg=distal_bend_deg,
        )

        return preshape_3d_family
