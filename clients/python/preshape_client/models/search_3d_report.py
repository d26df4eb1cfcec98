from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.finer_steps import FinerSteps
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.proof_3d_view import Proof3DView


T = TypeVar("T", bound="Search3DReport")


@_attrs_define
class Search3DReport:
    """
    Attributes:
        candidates_searched (int):
        chosen (int):
        mode (str):
        proof_spacing (float): The cell whose runs answer.
        proofs (list[Proof3DView]): Every simulation in order; `chosen` indexes the answer's.
        search_spacing (float): The cell of the search's and the first refinement's runs (the surrogate's dataset's).
        search_time_s (float):
        simulation_time_s (float):
        simulator_calls (int):
        stop_reason (str):
        finer_steps (FinerSteps | None | Unset): How the refinement went on at `proof_spacing` when that is finer than
            the search's cell (since 0.4.18; `None` otherwise): Newton steps there (`newton`, the approach question's) or
            the search cell's steps re-aimed by the two cells' offset (`reaim`, the preshape question's since 0.4.18).
    """

    candidates_searched: int
    chosen: int
    mode: str
    proof_spacing: float
    proofs: list[Proof3DView]
    search_spacing: float
    search_time_s: float
    simulation_time_s: float
    simulator_calls: int
    stop_reason: str
    finer_steps: FinerSteps | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        candidates_searched = self.candidates_searched

        chosen = self.chosen

        mode = self.mode

        proof_spacing = self.proof_spacing

        proofs = []
        for proofs_item_data in self.proofs:
            proofs_item = proofs_item_data.to_dict()
            proofs.append(proofs_item)

        search_spacing = self.search_spacing

        search_time_s = self.search_time_s

        simulation_time_s = self.simulation_time_s

        simulator_calls = self.simulator_calls

        stop_reason = self.stop_reason

        finer_steps: None | str | Unset
        if isinstance(self.finer_steps, Unset):
            finer_steps = UNSET
        elif isinstance(self.finer_steps, FinerSteps):
            finer_steps = self.finer_steps.value
        else:
            finer_steps = self.finer_steps

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "candidates_searched": candidates_searched,
                "chosen": chosen,
                "mode": mode,
                "proof_spacing": proof_spacing,
                "proofs": proofs,
                "search_spacing": search_spacing,
                "search_time_s": search_time_s,
                "simulation_time_s": simulation_time_s,
                "simulator_calls": simulator_calls,
                "stop_reason": stop_reason,
            }
        )
        if finer_steps is not UNSET:
            field_dict["finer_steps"] = finer_steps

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.proof_3d_view import Proof3DView  # noqa: PLC0415

        d = dict(src_dict)
        candidates_searched = d.pop("candidates_searched")

        chosen = d.pop("chosen")

        mode = d.pop("mode")

        proof_spacing = d.pop("proof_spacing")

        proofs = []
        _proofs = d.pop("proofs")
        for proofs_item_data in _proofs:
            proofs_item = Proof3DView.from_dict(proofs_item_data)

            proofs.append(proofs_item)

        search_spacing = d.pop("search_spacing")

        search_time_s = d.pop("search_time_s")

        simulation_time_s = d.pop("simulation_time_s")

        simulator_calls = d.pop("simulator_calls")

        stop_reason = d.pop("stop_reason")

        def _parse_finer_steps(data: object) -> FinerSteps | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                finer_steps_type_0 = FinerSteps(data)

                return finer_steps_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(FinerSteps | None | Unset, data)

        finer_steps = _parse_finer_steps(d.pop("finer_steps", UNSET))

        search_3d_report = cls(
            candidates_searched=candidates_searched,
            chosen=chosen,
            mode=mode,
            proof_spacing=proof_spacing,
            proofs=proofs,
            search_spacing=search_spacing,
            search_time_s=search_time_s,
            simulation_time_s=simulation_time_s,
            simulator_calls=simulator_calls,
            stop_reason=stop_reason,
            finer_steps=finer_steps,
        )

        search_3d_report.additional_properties = d
        return search_3d_report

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
