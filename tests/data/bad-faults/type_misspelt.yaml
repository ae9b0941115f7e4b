name: unknown-type
max_detection_time_s: 4
faults:
  - {channel: alpha, sensors: [1], type: biass, onset_s: 30}
