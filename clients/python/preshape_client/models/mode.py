from enum import StrEnum


class Mode(StrEnum):
    MLP = "mlp"
    SEARCH = "search"
    SEARCHREFINE = "search+refine"
    TANDEM = "tandem"

    def __str__(self) -> str:
        return str(self.value)
