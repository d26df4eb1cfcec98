from enum import StrEnum


class Immersion(StrEnum):
    FIRST_ORDER = "first_order"
    ZEROTH_ORDER = "zeroth_order"

    def __str__(self) -> str:
        return str(self.value)
