# what: a derived workflow that sets a parameter its base does not declare
# expect: 7:3: parameters.thetta: the base workflow declares no parameter 'thetta'
# contains: did you mean 'theta'
format: bedload-workflow/1
extends: ../../../workflows/bidisperse_bedload.yaml
parameters:
  thetta: {default: 0.6, unit: "1", doc: Shields number}
