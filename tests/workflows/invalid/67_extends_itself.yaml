# what: a workflow that extends itself (the loader used to refuse any chain; now it follows up to 8 levels)
# expect: 4:10: extends: more than 8 levels of `extends` (does a workflow extend itself?)
format: bedload-workflow/1
extends: 67_extends_itself.yaml
name: loop
