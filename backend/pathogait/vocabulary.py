"""The words every layer shares: the legs and the joints (one definition each)."""

#: The physical legs, as every request, result and table names them.
SIDES = ("right", "left")
#: The sagittal joints of one leg, proximal to distal (the order of every table and plot).
JOINTS = ("hip", "knee", "ankle")


def other_side(side: str) -> str:
    """The other physical leg."""
    return "left" if side == "right" else "right"
