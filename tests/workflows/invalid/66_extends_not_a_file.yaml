# what: extends naming a device, not a workflow file (reading it would never end)
# expect: 4:10: extends: the base workflow /dev/zero is not a readable file
format: bedload-workflow/1
extends: /dev/zero
name: endless
