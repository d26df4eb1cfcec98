from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.test_metrics_r2 import TestMetricsR2
    from ..models.test_metrics_rmse import TestMetricsRmse


T = TypeVar("T", bound="TestMetrics")


@_attrs_define
class TestMetrics:
    """Errors on the held-out test split, in physical units per output.

    Attributes:
        loss (float): Mean squared error in standardised units (the training loss).
        rmse (TestMetricsRmse): Root mean square error per output (degrees or metres; angles wrapped).
        r2 (TestMetricsR2 | Unset): Coefficient of determination per output, `1 - SSE / SST` about the test targets' own
            mean (angles: wrapped errors about the circular mean): the share of the held-out variance the network explains.
            Absent in checkpoints made before it was recorded.
    """

    loss: float
    rmse: TestMetricsRmse
    r2: TestMetricsR2 | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        loss = self.loss

        rmse = self.rmse.to_dict()

        r2: dict[str, Any] | Unset = UNSET
        if not isinstance(self.r2, Unset):
            r2 = self.r2.to_dict()

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "loss": loss,
                "rmse": rmse,
            }
        )
        if r2 is not UNSET:
            field_dict["r2"] = r2

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.test_metrics_r2 import TestMetricsR2  # noqa: PLC0415
        from ..models.test_metrics_rmse import TestMetricsRmse  # noqa: PLC0415

        d = dict(src_dict)
        loss = d.pop("loss")

        rmse = TestMetricsRmse.from_dict(d.pop("rmse"))

        _r2 = d.pop("r2", UNSET)
        r2: TestMetricsR2 | Unset
        if isinstance(_r2, Unset):
            r2 = UNSET
        else:
            r2 = TestMetricsR2.from_dict(_r2)

        test_metrics = cls(
            loss=loss,
            rmse=rmse,
            r2=r2,
        )

        test_metrics.additional_properties = d
        return test_metrics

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
