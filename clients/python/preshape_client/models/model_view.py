from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.test_metrics import TestMetrics


T = TypeVar("T", bound="ModelView")


@_attrs_define
class ModelView:
    """A checkpoint in the registry.

    Attributes:
        active (bool): Whether it is its map's active model.
        loadable (bool): Whether its checkpoint files load.
        map_ (str): `preshape` or `approach`: the inverse map it answers.
        name (str):
        dataset (None | str | Unset): The dataset it was trained on.
        evaluation (Any | Unset): The summary of its committed `evaluation.json`, when it has one.
        target (None | str | Unset): The quantity its targets are (`mean_moment_z`).
        test_metrics (None | TestMetrics | Unset): Its errors on the held-out split of that dataset.
        version (None | str | Unset): The first 12 hex digits of its weights' SHA-256; null when it cannot be loaded.
    """

    active: bool
    loadable: bool
    map_: str
    name: str
    dataset: None | str | Unset = UNSET
    evaluation: Any | Unset = UNSET
    target: None | str | Unset = UNSET
    test_metrics: None | TestMetrics | Unset = UNSET
    version: None | str | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.test_metrics import TestMetrics  # noqa: PLC0415

        active = self.active

        loadable = self.loadable

        map_ = self.map_

        name = self.name

        dataset: None | str | Unset
        if isinstance(self.dataset, Unset):
            dataset = UNSET
        else:
            dataset = self.dataset

        evaluation = self.evaluation

        target: None | str | Unset
        if isinstance(self.target, Unset):
            target = UNSET
        else:
            target = self.target

        test_metrics: dict[str, Any] | None | Unset
        if isinstance(self.test_metrics, Unset):
            test_metrics = UNSET
        elif isinstance(self.test_metrics, TestMetrics):
            test_metrics = self.test_metrics.to_dict()
        else:
            test_metrics = self.test_metrics

        version: None | str | Unset
        if isinstance(self.version, Unset):
            version = UNSET
        else:
            version = self.version

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "active": active,
                "loadable": loadable,
                "map": map_,
                "name": name,
            }
        )
        if dataset is not UNSET:
            field_dict["dataset"] = dataset
        if evaluation is not UNSET:
            field_dict["evaluation"] = evaluation
        if target is not UNSET:
            field_dict["target"] = target
        if test_metrics is not UNSET:
            field_dict["test_metrics"] = test_metrics
        if version is not UNSET:
            field_dict["version"] = version

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.test_metrics import TestMetrics  # noqa: PLC0415

        d = dict(src_dict)
        active = d.pop("active")

        loadable = d.pop("loadable")

        map_ = d.pop("map")

        name = d.pop("name")

        def _parse_dataset(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        dataset = _parse_dataset(d.pop("dataset", UNSET))

        evaluation = d.pop("evaluation", UNSET)

        def _parse_target(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        target = _parse_target(d.pop("target", UNSET))

        def _parse_test_metrics(data: object) -> None | TestMetrics | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                test_metrics_type_0 = TestMetrics.from_dict(data)

                return test_metrics_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | TestMetrics | Unset, data)

        test_metrics = _parse_test_metrics(d.pop("test_metrics", UNSET))

        def _parse_version(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        version = _parse_version(d.pop("version", UNSET))

        model_view = cls(
            active=active,
            loadable=loadable,
            map_=map_,
            name=name,
            dataset=dataset,
            evaluation=evaluation,
            target=target,
            test_metrics=test_metrics,
            version=version,
        )

        model_view.additional_properties = d
        return model_view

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
