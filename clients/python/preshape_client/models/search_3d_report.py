from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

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
