from enum import StrEnum


class MapKind(StrEnum):
    APPROACH = "approach"
    PRESHAPE = "preshape"

    def __str__(self) -> str:
        return str(self.value)
