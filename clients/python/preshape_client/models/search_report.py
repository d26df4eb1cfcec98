from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.candidate_report import CandidateReport
    from ..models.correction_view import CorrectionView
    from ..models.refine_report import RefineReport


T = TypeVar("T", bound="SearchReport")


@_attrs_define
class SearchReport:
    """How an answer was found: the candidates, each with its simulated moment, and the choice.

    Attributes:
        candidates (list[CandidateReport]):
        chosen (int):
        mode (str):
        reason (str):
        search_time_s (float):
        simulation_time_s (float):
        simulator_calls (int):
        correction (CorrectionView | None | Unset): What the correction by a finer cell did (`correct_spacing`, since
            0.4.5); `chosen` and `candidates` are then the search and refinement at the preset before it.
        refine (None | RefineReport | Unset): What the refinement with the simulator did (`search+refine`).
    """

    candidates: list[CandidateReport]
    chosen: int
    mode: str
    reason: str
    search_time_s: float
    simulation_time_s: float
    simulator_calls: int
    correction: CorrectionView | None | Unset = UNSET
    refine: None | RefineReport | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.correction_view import CorrectionView  # noqa: PLC0415
        from ..models.refine_report import RefineReport  # noqa: PLC0415

        candidates = []
        for candidates_item_data in self.candidates:
            candidates_item = candidates_item_data.to_dict()
            candidates.append(candidates_item)

        chosen = self.chosen

        mode = self.mode

        reason = self.reason

        search_time_s = self.search_time_s

        simulation_time_s = self.simulation_time_s

        simulator_calls = self.simulator_calls

        correction: dict[str, Any] | None | Unset
        if isinstance(self.correction, Unset):
            correction = UNSET
        elif isinstance(self.correction, CorrectionView):
            correction = self.correction.to_dict()
        else:
            correction = self.correction

        refine: dict[str, Any] | None | Unset
        if isinstance(self.refine, Unset):
            refine = UNSET
        elif isinstance(self.refine, RefineReport):
            refine = self.refine.to_dict()
        else:
            refine = self.refine

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "candidates": candidates,
                "chosen": chosen,
                "mode": mode,
                "reason": reason,
                "search_time_s": search_time_s,
                "simulation_time_s": simulation_time_s,
                "simulator_calls": simulator_calls,
            }
        )
        if correction is not UNSET:
            field_dict["correction"] = correction
        if refine is not UNSET:
            field_dict["refine"] = refine

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.candidate_report import CandidateReport  # noqa: PLC0415
        from ..models.correction_view import CorrectionView  # noqa: PLC0415
        from ..models.refine_report import RefineReport  # noqa: PLC0415

        d = dict(src_dict)
        candidates = []
        _candidates = d.pop("candidates")
        for candidates_item_data in _candidates:
            candidates_item = CandidateReport.from_dict(candidates_item_data)

            candidates.append(candidates_item)

        chosen = d.pop("chosen")

        mode = d.pop("mode")

        reason = d.pop("reason")

        search_time_s = d.pop("search_time_s")

        simulation_time_s = d.pop("simulation_time_s")

        simulator_calls = d.pop("simulator_calls")

        def _parse_correction(data: object) -> CorrectionView | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                correction_type_0 = CorrectionView.from_dict(data)

                return correction_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(CorrectionView | None | Unset, data)

        correction = _parse_correction(d.pop("correction", UNSET))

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

        search_report = cls(
            candidates=candidates,
            chosen=chosen,
            mode=mode,
            reason=reason,
            search_time_s=search_time_s,
            simulation_time_s=simulation_time_s,
            simulator_calls=simulator_calls,
            correction=correction,
            refine=refine,
        )

        search_report.additional_properties = d
        return search_report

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
