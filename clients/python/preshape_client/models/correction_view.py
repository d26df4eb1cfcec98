from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.candidate_report import CandidateReport
    from ..models.refine_report import RefineReport


T = TypeVar("T", bound="CorrectionView")


@_attrs_define
class CorrectionView:
    """What the correction by a finer cell did: the answer at the preset run at the finer cell, and, when it missed there,
    a second refinement at the preset aimed at the desired moment less the difference the finer run measured, whose
    answer was run at the finer cell too.

        Attributes:
            cfl (float):
            retargeted (list[CandidateReport]): The second refinement's runs at the preset; their `abs_error` is against its
                aim.
            second_chosen (bool): Whether the answer is the second (else the first).
            simulations (int): Simulations the correction ran, at both resolutions.
            spacing (float): The finer cell (m) and CFL number.
            stop_reason (str):
            wall_time_s (float):
            first_moment_z (float | None | Unset): The preset's answer (`candidates[chosen]`) run at the finer cell.
            offset (float | None | Unset): That finer run less the preset's run of the same hand (N m/m): how far the second
                refinement's aim moved from the desired moment; null when no second refinement ran.
            refine (None | RefineReport | Unset):
            second_moment_z (float | None | Unset): The second refinement's answer run at the finer cell, when it differs
                from the first.
    """

    cfl: float
    retargeted: list[CandidateReport]
    second_chosen: bool
    simulations: int
    spacing: float
    stop_reason: str
    wall_time_s: float
    first_moment_z: float | None | Unset = UNSET
    offset: float | None | Unset = UNSET
    refine: None | RefineReport | Unset = UNSET
    second_moment_z: float | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.refine_report import RefineReport  # noqa: PLC0415

        cfl = self.cfl

        retargeted = []
        for retargeted_item_data in self.retargeted:
            retargeted_item = retargeted_item_data.to_dict()
            retargeted.append(retargeted_item)

        second_chosen = self.second_chosen

        simulations = self.simulations

        spacing = self.spacing

        stop_reason = self.stop_reason

        wall_time_s = self.wall_time_s

        first_moment_z: float | None | Unset
        if isinstance(self.first_moment_z, Unset):
            first_moment_z = UNSET
        else:
            first_moment_z = self.first_moment_z

        offset: float | None | Unset
        if isinstance(self.offset, Unset):
            offset = UNSET
        else:
            offset = self.offset

        refine: dict[str, Any] | None | Unset
        if isinstance(self.refine, Unset):
            refine = UNSET
        elif isinstance(self.refine, RefineReport):
            refine = self.refine.to_dict()
        else:
            refine = self.refine

        second_moment_z: float | None | Unset
        if isinstance(self.second_moment_z, Unset):
            second_moment_z = UNSET
        else:
            second_moment_z = self.second_moment_z

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "cfl": cfl,
                "retargeted": retargeted,
                "second_chosen": second_chosen,
                "simulations": simulations,
                "spacing": spacing,
                "stop_reason": stop_reason,
                "wall_time_s": wall_time_s,
            }
        )
        if first_moment_z is not UNSET:
            field_dict["first_moment_z"] = first_moment_z
        if offset is not UNSET:
            field_dict["offset"] = offset
        if refine is not UNSET:
            field_dict["refine"] = refine
        if second_moment_z is not UNSET:
            field_dict["second_moment_z"] = second_moment_z

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.candidate_report import CandidateReport  # noqa: PLC0415
        from ..models.refine_report import RefineReport  # noqa: PLC0415

        d = dict(src_dict)
        cfl = d.pop("cfl")

        retargeted = []
        _retargeted = d.pop("retargeted")
        for retargeted_item_data in _retargeted:
            retargeted_item = CandidateReport.from_dict(retargeted_item_data)

            retargeted.append(retargeted_item)

        second_chosen = d.pop("second_chosen")

        simulations = d.pop("simulations")

        spacing = d.pop("spacing")

        stop_reason = d.pop("stop_reason")

        wall_time_s = d.pop("wall_time_s")

        def _parse_first_moment_z(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        first_moment_z = _parse_first_moment_z(d.pop("first_moment_z", UNSET))

        def _parse_offset(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        offset = _parse_offset(d.pop("offset", UNSET))

        def _parse_refine(data: object) -> None | RefineReport | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                refine_type_0 = RefineReport.from_dict(data)

                return refine_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | RefineReport | Unset, data)

        refine = _parse_refine(d.pop("refine", UNSET))

        def _parse_second_moment_z(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        second_moment_z = _parse_second_moment_z(d.pop("second_moment_z", UNSET))

        correction_view = cls(
            cfl=cfl,
            retargeted=retargeted,
            second_chosen=second_chosen,
            simulations=simulations,
            spacing=spacing,
            stop_reason=stop_reason,
            wall_time_s=wall_time_s,
            first_moment_z=first_moment_z,
            offset=offset,
            refine=refine,
            second_moment_z=second_moment_z,
        )

        correction_view.additional_properties = d
        return correction_view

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
