# Diagnosis thresholds, derived from simulation (never tuned to the scored cases):
# written by python -m benchmarks.diagnosis.calibrate; docs/diagnosis.md, "Thresholds".
reduction_threshold: 0.5811710949176201
reduction_thresholds:
  viscera: 0.23769328833152936
  heel_pad_bottoming: 0.23769328833152936
  heel_pad_hysteresis: 0.23769328833152936
  torque_onset: 0.23769328833152936
  arm_mass: 0.23769328833152936
  cubic_coupling: 0.23769328833152936
  plate_dynamics: 0.881186888338947
  pair: 0.23769328833152936
structure_threshold_percent: 1.1798836376864177
provenance:
  suite: 'benchmarks/diagnosis/suite.yaml: calibration (null subjects with nuisance,
    cases.py)'
  seeds: 1000-1058
  cases: 59
  quantile: 0.95
  order_statistic: 'the 57-th smallest of 59: a new null exceeds it with probability
    0.050 (distribution-free), per statistic'
  why: 'each threshold at the 95 % quantile of its null statistic: false-positive
    rate <= 5 % + 5 % = 10 % (union bound), margin for the small suite'
  statistics: 'reduction: max(best single''s held-out RMS reduction, pair''s reduction
    minus the best single''s) over candidates whose BIC improves; structure: the base''s
    held-out RMS error over the span [% of peak]'
  per_extension:
    c: 3.6099935281940816
    scale:
      viscera: 0.06584313419820359
      heel_pad_bottoming: 0.06584313419820359
      heel_pad_hysteresis: 0.06584313419820359
      torque_onset: 0.06584313419820359
      arm_mass: 0.06584313419820359
      cubic_coupling: 0.06584313419820359
      plate_dynamics: 0.2440965285552092
      pair: 0.06584313419820359
    floor: 0.06584313419820359
    order_statistic: 'the 57-th smallest of 59: exceeded by a new null with probability
      0.050'
    method: "s_X, the extension's own null scale: the 75 % quantile of its accepted-able\
      \ null reductions\n    max(D_X, 0) (0 where it was not refitted or its BIC did\
      \ not improve), floored at the median\n    |D| of every null refit (an extension\
      \ the nulls never move gets the suite's typical spread);\n    c: the distribution-free\
      \ 95 % order statistic of the studentised maximum max_X D_X / s_X over\n   \
      \ the nulls, so that the rule with every tau_X keeps a new null below all of\
      \ them with\n    probability >= 95 %."
  decision_uses: reduction_thresholds (per extension; reduction_threshold is the pooled
    one, kept for comparison)
  regenerate: python -m benchmarks.diagnosis.run calibration --out DIR && python -m
    benchmarks.diagnosis.calibrate DIR --write
  null_values:
  - name: C01
    seed: 1000
    d_star: 0.03401949658841452
    best_single: 0.03401949658841452
    pair_excess: -0.11003355157924177
    structure: 0.5653717626042503
  - name: C02
    seed: 1001
    d_star: 0.05441528383056915
    best_single: 0.05441528383056915
    pair_excess: -0.08456497284183917
    structure: 0.39977708091155373
  - name: C03
    seed: 1002
    d_star: 0.06832642628943575
    best_single: 0.05267691706600097
    pair_excess: 0.06832642628943575
    structure: 0.31231424293654425
  - name: C04
    seed: 1003
    d_star: 0.061272890025081406
    best_single: 0.061272890025081406
    pair_excess: 0.012351944759497413
    structure: 0.46028625626132896
  - name: C05
    seed: 1004
    d_star: 0.06092891510703613
    best_single: 0.06092891510703613
    pair_excess: 0.0501405202096078
    structure: 0.5257331522702252
  - name: C06
    seed: 1005
    d_star: 0.22190899815030718
    best_single: 0.22190899815030718
    pair_excess: 0.0
    structure: 0.39808783765202493
  - name: C07
    seed: 1006
    d_star: 0.17959329099072274
    best_single: 0.17959329099072274
    pair_excess: 0.09901529439957946
    structure: 0.588827819999859
  - name: C08
    seed: 1007
    d_star: 0.016038288993663774
    best_single: 0.007688604558390044
    pair_excess: 0.016038288993663774
    structure: 0.42912369810933415
  - name: C09
    seed: 1008
    d_star: 0.2800714416606648
    best_single: 0.2800714416606648
    pair_excess: 0.033843872968663535
    structure: 1.3555123787616186
  - name: C10
    seed: 1009
    d_star: 0.3508472144239143
    best_single: 0.3508472144239143
    pair_excess: -0.03183316650102985
    structure: 0.40327573568342234
  - name: C11
    seed: 1010
    d_star: 0.23116004030591408
    best_single: 0.23116004030591408
    pair_excess: -0.04079422002881694
    structure: 1.2017938055751256
  - name: C12
    seed: 1011
    d_star: 0.4767366104541003
    best_single: 0.4767366104541003
    pair_excess: -0.25578654146449964
    structure: 0.35767989572740355
  - name: C13
    seed: 1012
    d_star: 0.2421179921055695
    best_single: 0.2421179921055695
    pair_excess: -0.05453840304087487
    structure: 0.5901722074588044
  - name: C14
    seed: 1013
    d_star: 0.2513855764189319
    best_single: 0.2513855764189319
    pair_excess: -0.014784999506722407
    structure: 0.30279966611370157
  - name: C15
    seed: 1014
    d_star: 0.4268817914298979
    best_single: 0.4268817914298979
    pair_excess: 0.017813822477370733
    structure: 0.7461470604981418
  - name: C16
    seed: 1015
    d_star: 0.07409825726648223
    best_single: 0.07409825726648223
    pair_excess: -0.08369300501238397
    structure: 0.3906061366779944
  - name: C17
    seed: 1016
    d_star: 0.07632410492256081
    best_single: 0.07632410492256081
    pair_excess: 0.0
    structure: 0.24909391749759546
  - name: C18
    seed: 1017
    d_star: 0.11494071432043262
    best_single: 0.11494071432043262
    pair_excess: -0.2501342479272064
    structure: 0.8772395049623666
  - name: C19
    seed: 1018
    d_star: 0.09532951592828098
    best_single: 0.09532951592828098
    pair_excess: 0.06970307536015585
    structure: 0.5885824936048499
  - name: C20
    seed: 1019
    d_star: 0.03466727866633279
    best_single: 0.03466727866633279
    pair_excess: -0.03871978506352447
    structure: 0.23340498373342605
  - name: C21
    seed: 1020
    d_star: 0.3084704856503119
    best_single: 0.3084704856503119
    pair_excess: 0.04009164041358404
    structure: 0.9308005780952282
  - name: C22
    seed: 1021
    d_star: 0.07790710594080685
    best_single: 0.07790710594080685
    pair_excess: -0.15602550820280026
    structure: 0.87048476840371
  - name: C23
    seed: 1022
    d_star: 0.04355634624814542
    best_single: 0.04355634624814542
    pair_excess: 0.018295795332834208
    structure: 0.339910180612363
  - name: C24
    seed: 1023
    d_star: 0.0
    best_single: -0.030345134288542575
    pair_excess: -0.013959277772697343
    structure: 0.512819766531674
  - name: C25
    seed: 1024
    d_star: 0.03738465742439834
    best_single: 0.03738465742439834
    pair_excess: 0.0
    structure: 0.2793222817764379
  - name: C26
    seed: 1025
    d_star: 0.17168928577672382
    best_single: 0.17168928577672382
    pair_excess: 0.03065955234970108
    structure: 0.6113076589315544
  - name: C27
    seed: 1026
    d_star: 0.15213828938287277
    best_single: 0.15213828938287277
    pair_excess: -0.14815012811573203
    structure: 0.3263907657872993
  - name: C28
    seed: 1027
    d_star: 0.41013398729451056
    best_single: 0.41013398729451056
    pair_excess: 0.17505003168889888
    structure: 0.5964705710559817
  - name: C29
    seed: 1028
    d_star: 0.5811710949176201
    best_single: 0.5811710949176201
    pair_excess: -0.08373382285945485
    structure: 0.5530254990353767
  - name: C30
    seed: 1029
    d_star: 0.5475053417973409
    best_single: 0.5475053417973409
    pair_excess: 0.0004954405728428979
    structure: 0.4480001014558556
  - name: C31
    seed: 1030
    d_star: 0.022215962284691804
    best_single: 0.022215962284691804
    pair_excess: -0.011753444681668168
    structure: 0.417327121008154
  - name: C32
    seed: 1031
    d_star: 0.7030745711649526
    best_single: 0.7030745711649526
    pair_excess: -0.2043575867137809
    structure: 1.0299975954311433
  - name: C33
    seed: 1032
    d_star: 0.0028053829396005314
    best_single: 0.0028053829396005314
    pair_excess: -0.01338857209216393
    structure: 0.9612676255821975
  - name: C34
    seed: 1033
    d_star: 0.14793653426000442
    best_single: 0.14793653426000442
    pair_excess: 0.08590661382079767
    structure: 0.3882941919663064
  - name: C35
    seed: 1034
    d_star: 0.07521756448818251
    best_single: 0.07521756448818251
    pair_excess: -0.03790107065036885
    structure: 0.3671034715652714
  - name: C36
    seed: 1035
    d_star: 0.17350073273396194
    best_single: 0.17350073273396194
    pair_excess: 0.0
    structure: 0.46962386765604214
  - name: C37
    seed: 1036
    d_star: 0.09193011005394613
    best_single: 0.009551691696467857
    pair_excess: 0.09193011005394613
    structure: 0.4977590565170781
  - name: C38
    seed: 1037
    d_star: 0.7848153934646532
    best_single: 0.7848153934646532
    pair_excess: 0.0035043304813510145
    structure: 1.1798836376864177
  - name: C39
    seed: 1038
    d_star: 0.16828306306426688
    best_single: 0.16828306306426688
    pair_excess: 0.004500929526033315
    structure: 0.27130994721817037
  - name: C40
    seed: 1039
    d_star: 0.04107601034618458
    best_single: 0.04107601034618458
    pair_excess: -0.07748464981496628
    structure: 0.6352503146918342
  - name: C41
    seed: 1040
    d_star: 0.4314787824892574
    best_single: 0.4314787824892574
    pair_excess: 0.05679880140416638
    structure: 0.5852607817513771
  - name: C42
    seed: 1041
    d_star: 0.10488684123235759
    best_single: 0.10488684123235759
    pair_excess: 0.05053481908651336
    structure: 0.24242573741641596
  - name: C43
    seed: 1042
    d_star: 0.5222973543582329
    best_single: 0.5222973543582329
    pair_excess: -0.0020685867386432966
    structure: 0.7227301772821682
  - name: C44
    seed: 1043
    d_star: 0.03705469797328964
    best_single: 0.03705469797328964
    pair_excess: 0.0
    structure: 0.468929899759189
  - name: C45
    seed: 1044
    d_star: 0.0
    best_single: 0.0
    pair_excess: 0.0
    structure: 0.9410191143120478
  - name: C46
    seed: 1045
    d_star: 0.13285478504857706
    best_single: 0.13285478504857706
    pair_excess: -0.08990450726849863
    structure: 0.4884611645681091
  - name: C47
    seed: 1046
    d_star: 0.07079481624681838
    best_single: 0.07079481624681838
    pair_excess: -0.017384829718175454
    structure: 0.5105099043199234
  - name: C48
    seed: 1047
    d_star: 0.23769328833152936
    best_single: 0.23769328833152936
    pair_excess: 0.0053888779280311105
    structure: 1.035267498047573
  - name: C49
    seed: 1048
    d_star: 0.5777524502763591
    best_single: 0.5777524502763591
    pair_excess: -0.009303541125421644
    structure: 0.5742440951674523
  - name: C50
    seed: 1049
    d_star: 0.14041868529027757
    best_single: 0.14041868529027757
    pair_excess: 0.032477442464997064
    structure: 0.1732149128324056
  - name: C51
    seed: 1050
    d_star: 0.3693189010095823
    best_single: 0.3693189010095823
    pair_excess: 0.10383042472451764
    structure: 0.7674255276462089
  - name: C52
    seed: 1051
    d_star: 0.0
    best_single: -0.006337592799235736
    pair_excess: -0.029971868330380236
    structure: 0.26890681046446513
  - name: C53
    seed: 1052
    d_star: 0.030699772852738505
    best_single: -0.04781266283772578
    pair_excess: 0.030699772852738505
    structure: 0.20288460384925353
  - name: C54
    seed: 1053
    d_star: 0.0
    best_single: -0.12490494612413139
    pair_excess: 0.0
    structure: 0.7509113474661326
  - name: C55
    seed: 1054
    d_star: 0.126019777116274
    best_single: 0.126019777116274
    pair_excess: 0.024889749401616923
    structure: 0.18748567177929554
  - name: C56
    seed: 1055
    d_star: 0.04791458179997532
    best_single: 0.04791458179997532
    pair_excess: 0.0026613687186510804
    structure: 0.25097165938883365
  - name: C57
    seed: 1056
    d_star: 0.009400702525902416
    best_single: 0.009400702525902416
    pair_excess: 0.0
    structure: 0.4533849985662962
  - name: C58
    seed: 1057
    d_star: 0.06682444872474091
    best_single: 0.06682444872474091
    pair_excess: 0.03674242016265172
    structure: 0.46558576712910793
  - name: C59
    seed: 1058
    d_star: 0.10742277196160854
    best_single: 0.10742277196160854
    pair_excess: -0.18766265233423285
    structure: 0.4836299482435902
