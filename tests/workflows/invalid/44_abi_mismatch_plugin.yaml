# what: a plugin built for another framework ABI
# expect: 5:11: plugins[0]: plugin library
# contains: was built for another framework: framework ABI 3 (host 2)
format: bedload-workflow/1
plugins: [abi_mismatch]
components: {}
schedule: []
run: {time_step: 1.0e-3, end_time: 1.0}
