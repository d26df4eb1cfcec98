from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Literal, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="TrainJob")


@_attrs_define
class TrainJob:
    """Trains an inverse MLP on `dataset` and registers it as model `name` (the active model of its map when `activate`);
    unset fields take `TrainConfig::default`'s values.

        Attributes:
            dataset (str): A dataset of the data directory or a committed one, by name.
            kind (Literal['train']):
            name (str): The model's name, as a dataset's.
            activate (bool | Unset):  Default: False.
            hidden (list[int] | Unset):
            max_epochs (int | Unset):  Default: 600.
            seed (int | Unset):  Default: 2026.
    """

    dataset: str
    kind: Literal["train"]
    name: str
    activate: bool | Unset = False
    hidden: list[int] | Unset = UNSET
    max_epochs: int | Unset = 600
    seed: int | Unset = 2026

    def to_dict(self) -> dict[str, Any]:
        dataset = self.dataset

        kind = self.kind

        name = self.name

        activate = self.activate

        hidden: list[int] | Unset = UNSET
        if not isinstance(self.hidden, Unset):
            hidden = self.hidden

        max_epochs = self.max_epochs

        seed = self.seed

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "dataset": dataset,
                "kind": kind,
                "name": name,
            }
        )
        if activate is not UNSET:
            field_dict["activate"] = activate
        if hidden is not UNSET:
            field_dict["hidden"] = hidden
        if max_epochs is not UNSET:
            field_dict["max_epochs"] = max_epochs
        if seed is not UNSET:
            field_dict["seed"] = seed

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        dataset = d.pop("dataset")

        kind = cast(Literal["train"], d.pop("kind"))
        if kind != "train":
            raise ValueError(f"kind must match const 'train', got '{kind}'")

        name = d.pop("name")

        activate = d.pop("activate", UNSET)

        hidden = cast(list[int], d.pop("hidden", UNSET))

        max_epochs = d.pop("max_epochs", UNSET)

        seed = d.pop("seed", UNSET)

        train_job = cls(
            dataset=dataset,
            kind=kind,
            name=name,
            activate=activate,
            hidden=hidden,
            max_epochs=max_epochs,
            seed=seed,
        )

        return train_job
