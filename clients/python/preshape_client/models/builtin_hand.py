from enum import StrEnum


class BuiltinHand(StrEnum):
    FIVE_FINGER = "five_finger"
    PINCH = "pinch"

    def __str__(self) -> str:
        return str(self.value)
