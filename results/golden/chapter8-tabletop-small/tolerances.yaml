# Tolerances for `hribench check RUN --against <this folder>` (experiments/harness/check.h).
# A numeric cell passes when |golden - run| <= abs OR <= rel * |golden|;
# text cells must match exactly. Per table and column, e.g.:
#   tables:
#     table_3_3_descriptor_cv_accuracy:
#       visual_mean: {abs: 0.5}
#       visual_std: {abs: 1.0, rel: 0.05}
default: {abs: 0, rel: 0}
tables: {}
