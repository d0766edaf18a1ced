# biofid_importer: `biofid import` — a load-case folder of a public HBM validation repository
# (the layout of saferhbm/validation) read (import_source.h) and written as a draft catalog
# entry, its data with provenance, and a response set per model (import_draft.h).
biofid_library(biofid_importer
  SOURCES
    git_checkout.cc
    import_draft.cc
    import_source.cc
  DEPENDS biofid_readers biofid_core)
