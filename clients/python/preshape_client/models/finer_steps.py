from enum import StrEnum


class FinerSteps(StrEnum):
    NEWTON = "newton"
    REAIM = "reaim"

    def __str__(self) -> str:
        return str(self.value)
