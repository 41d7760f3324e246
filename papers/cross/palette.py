"""The study's colour per method, shared by its figures."""

from __future__ import annotations

from papers.cross.registry import METHODS

#: one hue per method (matplotlib's tab20 pairs: a method behind the offset-free correction in the light
#: shade of its own method's hue), the do-nothing baseline black
_HUES = ("p1_kmpc", "p1_nn", "p1_method1", "p3_koopman_1", "p3_koopman_2", "p3_koopman_3", "p3_tf",
         "p2_fuzzy_pid", "p4_hybrid_pi")  # fmt: skip
COLORS = ({m: f"tab:{c}" for m, c in zip(_HUES, ("blue", "orange", "green", "red", "purple", "brown", "pink",
                                                   "olive", "cyan"), strict=True)}
          | {f"{m}_offset_free": c for m, c in (("p1_kmpc", "#aec7e8"), ("p1_nn", "#ffbb78"),
                                               ("p1_method1", "#98df8a"))}
          | {"do_nothing": "black", "simc_pi": "tab:gray"})  # fmt: skip
assert set(COLORS) == set(METHODS), "every method of the study needs its colour"
