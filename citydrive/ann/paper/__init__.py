"""The paper's neural-network engine: its data, scaling, published weights and Table 3.

scaling    eq. 10 with Table 5's ranges (`PaperScaling`), `MinMaxScaler`
table5     Table 5 and what it implies about the paper's data set
dataset    the 1874/40 data set from `PaperEngine` runs
metrics    RMS, the paper's R^2, the coefficient of determination, MAPE
published  the paper's LM-7 weights (Table 4, eq. 9)
table      Table 3 re-measured (`citydrive ann paper-table`)
"""
