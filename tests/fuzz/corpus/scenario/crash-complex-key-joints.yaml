robot:
  joints:
    ? [LF_HFE]
    : 0.5
