# The risk acceptability policy (ISO 14971 4.2): the scales of severity and probability of
# harm, and which of their combinations are acceptable. Read by scripts/check-traceability.sh:
# every hazard's risk after its controls must not be U, and an R needs its `residual`
# argument (reduced as far as possible, and the benefit of the therapy outweighs it).
#
# Probability of harm. For a cause in the software, the probability that the software fails
# is not estimated: it is taken as 1 (IEC/TR 80002-1, ISO/TR 24971). The figure is then the
# probability that the failure, once it happens, goes on to hurt the patient, per session in
# which the cause occurs; controls lower it only where they do not depend on the failing
# part (another check, another thread, the drive, the mechanics).

severity:
  - negligible   # 1: discomfort or inconvenience, no injury
  - minor        # 2: a temporary injury that needs no medical care (a bruise, soreness)
  - serious      # 3: an injury that needs medical care (a sprain, a skin wound, a pinched finger), or a delayed or wrong therapy decision
  - critical     # 4: a permanent impairment (a fracture, a dislocated shoulder, a torn tendon or ligament, a nerve injury)
  - catastrophic # 5: death

probability:
  - improbable   # 1: fewer than 1 in 10,000
  - remote       # 2: 1 in 10,000 to 1 in 1,000
  - occasional   # 3: 1 in 1,000 to 1 in 100
  - probable     # 4: 1 in 100 to 1 in 10
  - frequent     # 5: more than 1 in 10

# Rows: severity 1 to 5. Letters: probability 1 to 5. A acceptable, R reduce as far as
# possible (residual argued), U unacceptable.
acceptability:
  - AAAAR   # negligible
  - AAARU   # minor
  - AARUU   # serious
  - ARUUU   # critical
  - RRUUU   # catastrophic
