# what: two plugins registering the drag type 'stokes'
# expect: 5:24: plugins[1]: duplicate drag_closure type 'stokes': registered by
# contains: libbedload_duplicate_stokes.so
format: bedload-workflow/1
plugins: [drag_stokes, duplicate_stokes]
components: {}
schedule: []
run: {time_step: 1.0e-3, end_time: 1.0}
