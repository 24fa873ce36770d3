terrain:
  features:
    - ? [step]
      : {x: 1, height: 0.1}
