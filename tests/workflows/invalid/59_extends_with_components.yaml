# what: a derived workflow that also declares components (only parameter defaults may change)
# expect: 6:1: components: unknown key 'components'
format: bedload-workflow/1
extends: ../../../workflows/bidisperse_bedload.yaml
name: mine
components:
  extra: {kind: drag_closure, type: stokes}
