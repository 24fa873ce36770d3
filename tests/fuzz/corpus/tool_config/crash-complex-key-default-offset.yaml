footholds:
  default_offset:
    ? [LF]
    : {x: 0.1}
