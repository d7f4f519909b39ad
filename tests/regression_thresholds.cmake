# Quality floors checked by the regression tests, raised as the detector improves (keep a small
# margin under what a clean release build measures; the measured value is in the comment).
set(DECK_MIN_F1_REAL 0.0)  # baseline detector; raised by the detector work
