arm:
  reach: !degrees 90
  offset: 0.05
  names: [a, b]
  n: 3
  s: '3'
