# field: estimator
# message: unknown estimator 'kalmann'; expected kalman or ground_truth
name: bad
duration_s: 5
estimator: kalmann
