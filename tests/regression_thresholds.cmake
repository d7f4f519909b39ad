# Quality floors checked by the regression tests, raised as the detector improves (keep a small
# margin under what a clean release build measures; the measured value is in the comment).
# Overall F1 of `deckbench eval` on the shared MBZIRC frames: measured 0.9956 (2026-12-15, after
# the occlusion-aware verification); 0.993 leaves about three frames of margin.
set(DECK_MIN_F1_REAL 0.993)
