# what: two relays feeding each other without a lag
# expect: 9:3: graph: cycle without a lagged edge: first -> second -> first; mark the coupling edge with `lag: 1` (its consumer then reads the previou
format: bedload-workflow/1
plugins: [test_nodes]
components:
  first: {kind: averager, type: relay}
  second: {kind: averager, type: relay}
graph:
  - {from: first.out, to: second.in}
  - {from: second.out, to: first.in}
schedule:
  - {every: 1, run: [first, second]}
run: {time_step: 1.0e-3, end_time: 1.0}
