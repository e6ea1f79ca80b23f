# what: the document is a list
# expect: 3:1: a workflow must be a mapping with keys format, name, description, parameters, physics, plugins, components, graph, schedule, run
- format: bedload-workflow/1
- components: {}
