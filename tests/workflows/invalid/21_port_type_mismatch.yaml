# what: a writer fed from a port of another type
# expect: 10:5: graph[0]: port type mismatch: source.data gives other_data but writer.series takes time_series
format: bedload-workflow/1
plugins: [test_nodes]
components:
  source: {kind: stage, type: other_source}
  count: {kind: stage, type: counter}
  writer: {kind: post_processor, type: series_writer}
graph:
  - {from: source.data, to: writer.series}
schedule:
  - {every: 1, run: [source, count, writer]}
run: {time_step: auto, end_time: 1.0}
