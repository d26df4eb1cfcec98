from enum import StrEnum


class Preset(StrEnum):
    ACCURATE = "accurate"
    FAST = "fast"
    STANDARD = "standard"

    def __str__(self) -> str:
        return str(self.value)
