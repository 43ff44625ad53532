# Diagnosis thresholds, derived from simulation (never tuned to the scored cases):
# written by python -m benchmarks.diagnosis.calibrate; docs/diagnosis.md, "Thresholds".
reduction_threshold: 0.5809363321989564
reduction_thresholds:
  viscera: 0.24165760134919997
  heel_pad_bottoming: 0.24165760134919997
  heel_pad_hysteresis: 0.3085544040722286
  torque_onset: 0.24165760134919997
  arm_mass: 0.24165760134919997
  cubic_coupling: 0.24165760134919997
  plate_dynamics: 0.7870168511937286
  pair: 0.24165760134919997
structure_threshold_percent: 1.4744123816258012
provenance:
  suite: 'benchmarks/diagnosis/suite.yaml: calibration (null subjects: model-made
    with nuisance, cases.py; generator-made, generated.py)'
  seeds: 1000-9019
  cases: 79
  quantile: 0.95
  why: 'each threshold at the 95 % quantile of its null statistic, the larger of the
    two kinds'': false-positive rate <= 5 % + 5 % = 10 % (union bound) on each kind
    of null'
  statistics: 'reduction: max(best single''s held-out RMS reduction, pair''s reduction
    minus the best single''s) over every refitted candidate; structure: the base''s
    held-out RMS error over the span [% of peak]'
  per_extension_method: "s_X, the extension's own null scale: the 75 % quantile of\
    \ its null reductions max(D_X, 0) (0\n    where it was not refitted), floored\
    \ at the median |D| of every null refit (an extension the nulls never move gets\
    \ the suite's typical spread);\n    c: the distribution-free 95 % order statistic\
    \ of the studentised maximum max_X D_X / s_X over\n    the nulls, so that the\
    \ rule with every tau_X keeps a new null below all of them with\n    probability\
    \ >= 95 %."
  kinds:
    'null':
      what: model-made (the model's own output with nuisance, cases.py)
      cases: 59
      seeds: 1000-1058
      order_statistic: 'the 57-th smallest of 59: a new null exceeds it with probability
        0.050 (distribution-free), per statistic'
      reduction_threshold: 0.5809363321989564
      structure_threshold_percent: 1.1798041548245353
      reduction_thresholds:
        viscera: 0.24165760134919997
        heel_pad_bottoming: 0.24165760134919997
        heel_pad_hysteresis: 0.3085544040722286
        torque_onset: 0.24165760134919997
        arm_mass: 0.24165760134919997
        cubic_coupling: 0.24165760134919997
        plate_dynamics: 0.7870168511937286
        pair: 0.24165760134919997
      per_extension:
        c: 3.9445413870327903
        scale:
          viscera: 0.06126380170420331
          heel_pad_bottoming: 0.06126380170420331
          heel_pad_hysteresis: 0.07822313769772182
          torque_onset: 0.06126380170420331
          arm_mass: 0.06126380170420331
          cubic_coupling: 0.06126380170420331
          plate_dynamics: 0.19952049528012372
          pair: 0.06126380170420331
        floor: 0.06126380170420331
        order_statistic: 'the 57-th smallest of 59: exceeded by a new null with probability
          0.050'
    generator_null:
      what: generator-made (pipeline.synthetic's files through the workflow's adapters,
        generated.py)
      cases: 20
      seeds: 9000-9019
      order_statistic: 'the 20-th smallest of 20: a new null exceeds it with probability
        0.048 (distribution-free), per statistic'
      reduction_threshold: 0.14670679090119632
      structure_threshold_percent: 1.4744123816258012
      reduction_thresholds:
        viscera: 0.1624806116129386
        heel_pad_bottoming: 0.10569247900465562
        heel_pad_hysteresis: 0.1373670290416499
        torque_onset: 0.10569247900465562
        arm_mass: 0.10569247900465562
        cubic_coupling: 0.10569247900465562
        plate_dynamics: 0.10569247900465562
        pair: 0.14831818762751037
      per_extension:
        c: 2.357427851544243
        scale:
          viscera: 0.06892283532940574
          heel_pad_bottoming: 0.04483381280806592
          heel_pad_hysteresis: 0.0582698761922521
          torque_onset: 0.04483381280806592
          arm_mass: 0.04483381280806592
          cubic_coupling: 0.04483381280806592
          plate_dynamics: 0.04483381280806592
          pair: 0.0629152606008086
        floor: 0.04483381280806592
        order_statistic: 'the 20-th smallest of 20: exceeded by a new null with probability
          0.048'
  decision_uses: reduction_thresholds (per extension; reduction_threshold is the pooled
    one, kept for comparison), structure_threshold_percent
  regenerate: python -m benchmarks.diagnosis --subset calibration --recalibrate --out
    DIR && python -m benchmarks.diagnosis.calibrate DIR --write
  null_values:
  - name: cal-null-r01
    seed: 1000
    d_star: 0.0365886778324811
    best_single: 0.0365886778324811
    pair_excess: -0.11073775997185242
    structure: 0.5661240543793409
    kind: 'null'
  - name: cal-null-r02
    seed: 1001
    d_star: 0.05114868595776878
    best_single: 0.05114868595776878
    pair_excess: -0.07938056759792578
    structure: 0.3982880043842971
    kind: 'null'
  - name: cal-null-r03
    seed: 1002
    d_star: 0.06878133976018108
    best_single: 0.04598370761581749
    pair_excess: 0.06878133976018108
    structure: 0.31078862967457477
    kind: 'null'
  - name: cal-null-r04
    seed: 1003
    d_star: 0.06125640958406031
    best_single: 0.06125640958406031
    pair_excess: 0.01219066376136535
    structure: 0.4599214894718959
    kind: 'null'
  - name: cal-null-r05
    seed: 1004
    d_star: 0.060857365368864214
    best_single: 0.060857365368864214
    pair_excess: 0.04988181207751763
    structure: 0.5256324792488292
    kind: 'null'
  - name: cal-null-r06
    seed: 1005
    d_star: 0.21639122985824288
    best_single: 0.21639122985824288
    pair_excess: 0.0
    structure: 0.395802358269009
    kind: 'null'
  - name: cal-null-r07
    seed: 1006
    d_star: 0.18317247228670686
    best_single: 0.18317247228670686
    pair_excess: 0.0998823113454691
    structure: 0.5914735146527133
    kind: 'null'
  - name: cal-null-r08
    seed: 1007
    d_star: 0.014106453339982283
    best_single: 0.010749731457501133
    pair_excess: 0.014106453339982283
    structure: 0.42936667319680144
    kind: 'null'
  - name: cal-null-r09
    seed: 1008
    d_star: 0.23121004347480123
    best_single: 0.23121004347480123
    pair_excess: 0.045749587395249036
    structure: 1.3554204047028418
    kind: 'null'
  - name: cal-null-r10
    seed: 1009
    d_star: 0.350529479191068
    best_single: 0.350529479191068
    pair_excess: -0.032249029287570674
    structure: 0.40320052156027103
    kind: 'null'
  - name: cal-null-r11
    seed: 1010
    d_star: 0.23565497757967968
    best_single: 0.23565497757967968
    pair_excess: -0.005135620343184932
    structure: 1.2055381272231924
    kind: 'null'
  - name: cal-null-r12
    seed: 1011
    d_star: 0.4768653354588026
    best_single: 0.4768653354588026
    pair_excess: -0.004108032202026712
    structure: 0.358219627830044
    kind: 'null'
  - name: cal-null-r13
    seed: 1012
    d_star: 0.24275697899433857
    best_single: 0.24275697899433857
    pair_excess: -0.034245471472324485
    structure: 0.5903598062557552
    kind: 'null'
  - name: cal-null-r14
    seed: 1013
    d_star: 0.2435473769198998
    best_single: 0.2435473769198998
    pair_excess: 0.012112465720505061
    structure: 0.3025338205767421
    kind: 'null'
  - name: cal-null-r15
    seed: 1014
    d_star: 0.42614784041243825
    best_single: 0.42614784041243825
    pair_excess: 0.016801695895046875
    structure: 0.7450869866630098
    kind: 'null'
  - name: cal-null-r16
    seed: 1015
    d_star: 0.061271193824346315
    best_single: 0.061271193824346315
    pair_excess: -0.06295095208001322
    structure: 0.3910928276938092
    kind: 'null'
  - name: cal-null-r17
    seed: 1016
    d_star: 0.0768398841656216
    best_single: 0.0768398841656216
    pair_excess: -0.2034366421834758
    structure: 0.24917931420836587
    kind: 'null'
  - name: cal-null-r18
    seed: 1017
    d_star: 0.10942243910016669
    best_single: 0.10942243910016669
    pair_excess: 0.022133720331545814
    structure: 0.8702685383111466
    kind: 'null'
  - name: cal-null-r19
    seed: 1018
    d_star: 0.09572981466873753
    best_single: 0.09572981466873753
    pair_excess: 0.0717370222715914
    structure: 0.5888449676501406
    kind: 'null'
  - name: cal-null-r20
    seed: 1019
    d_star: 0.0338773742080648
    best_single: 0.0338773742080648
    pair_excess: -0.07503319172915368
    structure: 0.2334373425322753
    kind: 'null'
  - name: cal-null-r21
    seed: 1020
    d_star: 0.30473608953988385
    best_single: 0.30473608953988385
    pair_excess: 0.05730953267280425
    structure: 0.9260911962342893
    kind: 'null'
  - name: cal-null-r22
    seed: 1021
    d_star: 0.09248080940535697
    best_single: 0.09248080940535697
    pair_excess: -0.16698811418271708
    structure: 0.873387320513003
    kind: 'null'
  - name: cal-null-r23
    seed: 1022
    d_star: 0.043548013212038716
    best_single: 0.043548013212038716
    pair_excess: 0.017784793784835107
    structure: 0.3401735046235782
    kind: 'null'
  - name: cal-null-r24
    seed: 1023
    d_star: 0.0
    best_single: -0.025444941153893286
    pair_excess: -0.01462535311368085
    structure: 0.5108798467584305
    kind: 'null'
  - name: cal-null-r25
    seed: 1024
    d_star: 0.03683905467558768
    best_single: 0.03683905467558768
    pair_excess: -0.1968715605857787
    structure: 0.27932501487539174
    kind: 'null'
  - name: cal-null-r26
    seed: 1025
    d_star: 0.158612046045994
    best_single: 0.158612046045994
    pair_excess: 0.049070150468892626
    structure: 0.6109631397653239
    kind: 'null'
  - name: cal-null-r27
    seed: 1026
    d_star: 0.1535050223537534
    best_single: 0.1535050223537534
    pair_excess: -0.1498335445006802
    structure: 0.326253051288788
    kind: 'null'
  - name: cal-null-r28
    seed: 1027
    d_star: 0.44874442680125703
    best_single: 0.13600747309378414
    pair_excess: 0.44874442680125703
    structure: 0.5959270170453908
    kind: 'null'
  - name: cal-null-r29
    seed: 1028
    d_star: 0.5809363321989564
    best_single: 0.5809363321989564
    pair_excess: -0.08322924542696597
    structure: 0.5527723436727289
    kind: 'null'
  - name: cal-null-r30
    seed: 1029
    d_star: 0.5537736814187693
    best_single: 0.5537736814187693
    pair_excess: -0.0029588585562853043
    structure: 0.4479889883129834
    kind: 'null'
  - name: cal-null-r31
    seed: 1030
    d_star: 0.018764730227691206
    best_single: 0.018764730227691206
    pair_excess: -0.008936948578523563
    structure: 0.41663200411144297
    kind: 'null'
  - name: cal-null-r32
    seed: 1031
    d_star: 0.7007485534190004
    best_single: 0.7007485534190004
    pair_excess: -0.2065654346271507
    structure: 1.0292115370946264
    kind: 'null'
  - name: cal-null-r33
    seed: 1032
    d_star: 0.0020536357963473195
    best_single: 0.0020536357963473195
    pair_excess: -0.013853646537122954
    structure: 0.9606291614940324
    kind: 'null'
  - name: cal-null-r34
    seed: 1033
    d_star: 0.14901409087003492
    best_single: 0.14901409087003492
    pair_excess: 0.08539075997839474
    structure: 0.3885273034939821
    kind: 'null'
  - name: cal-null-r35
    seed: 1034
    d_star: 0.07595676309552613
    best_single: 0.07595676309552613
    pair_excess: -0.03789667935313823
    structure: 0.36712378539383156
    kind: 'null'
  - name: cal-null-r36
    seed: 1035
    d_star: 0.17387990079140325
    best_single: 0.17387990079140325
    pair_excess: -0.2089888499025906
    structure: 0.46924679765798594
    kind: 'null'
  - name: cal-null-r37
    seed: 1036
    d_star: 0.08454324915528677
    best_single: 0.017135968197906526
    pair_excess: 0.08454324915528677
    structure: 0.49702033423415537
    kind: 'null'
  - name: cal-null-r38
    seed: 1037
    d_star: 0.7870168511937286
    best_single: 0.7870168511937286
    pair_excess: 0.0012300394259804337
    structure: 1.1798041548245353
    kind: 'null'
  - name: cal-null-r39
    seed: 1038
    d_star: 0.1678309470854462
    best_single: 0.1678309470854462
    pair_excess: 0.0050927427582435625
    structure: 0.27130996557417275
    kind: 'null'
  - name: cal-null-r40
    seed: 1039
    d_star: 0.03875849004855747
    best_single: 0.03875849004855747
    pair_excess: -0.07628880480805
    structure: 0.6346507989414865
    kind: 'null'
  - name: cal-null-r41
    seed: 1040
    d_star: 0.4315654028094422
    best_single: 0.4315654028094422
    pair_excess: 0.05702422044095368
    structure: 0.58531984347549
    kind: 'null'
  - name: cal-null-r42
    seed: 1041
    d_star: 0.10435490481578036
    best_single: 0.10435490481578036
    pair_excess: 0.050896387219062866
    structure: 0.24229003750130973
    kind: 'null'
  - name: cal-null-r43
    seed: 1042
    d_star: 0.52748598310374
    best_single: 0.52748598310374
    pair_excess: -0.0019083348157111768
    structure: 0.7229709828588385
    kind: 'null'
  - name: cal-null-r44
    seed: 1043
    d_star: 0.041185333870006
    best_single: 0.041185333870006
    pair_excess: 0.008707102328182947
    structure: 0.47058636287482675
    kind: 'null'
  - name: cal-null-r45
    seed: 1044
    d_star: 0.19020340669085534
    best_single: 0.19020340669085534
    pair_excess: 0.02076635778538638
    structure: 0.9410278918427117
    kind: 'null'
  - name: cal-null-r46
    seed: 1045
    d_star: 0.1326327334785523
    best_single: 0.1326327334785523
    pair_excess: -0.08929281253842958
    structure: 0.488574575242603
    kind: 'null'
  - name: cal-null-r47
    seed: 1046
    d_star: 0.07737454549624967
    best_single: 0.07737454549624967
    pair_excess: -0.021792836938876792
    structure: 0.5130757200995515
    kind: 'null'
  - name: cal-null-r48
    seed: 1047
    d_star: 0.24883811071873885
    best_single: 0.24883811071873885
    pair_excess: -0.005465425251738321
    structure: 1.0366686152580746
    kind: 'null'
  - name: cal-null-r49
    seed: 1048
    d_star: 0.5715966445590065
    best_single: 0.5715966445590065
    pair_excess: 0.0028307829789360195
    structure: 0.5745995375793083
    kind: 'null'
  - name: cal-null-r50
    seed: 1049
    d_star: 0.12611037649684043
    best_single: 0.12611037649684043
    pair_excess: 0.07002721209423457
    structure: 0.17554071417629502
    kind: 'null'
  - name: cal-null-r51
    seed: 1050
    d_star: 0.3659515107907366
    best_single: 0.3659515107907366
    pair_excess: 0.03728366030293728
    structure: 0.7675193137859894
    kind: 'null'
  - name: cal-null-r52
    seed: 1051
    d_star: 0.0
    best_single: -0.003762747583605286
    pair_excess: -0.028734737436105773
    structure: 0.26971178578537236
    kind: 'null'
  - name: cal-null-r53
    seed: 1052
    d_star: 0.0
    best_single: -0.04606754517598621
    pair_excess: -0.042617475895711854
    structure: 0.20295283370889397
    kind: 'null'
  - name: cal-null-r54
    seed: 1053
    d_star: 0.0
    best_single: -0.0054900532028014926
    pair_excess: -0.03512261949061091
    structure: 0.7516690347108566
    kind: 'null'
  - name: cal-null-r55
    seed: 1054
    d_star: 0.13532611887117207
    best_single: 0.13532611887117207
    pair_excess: 0.02715525584909939
    structure: 0.18950299746454025
    kind: 'null'
  - name: cal-null-r56
    seed: 1055
    d_star: 0.04857733136380815
    best_single: 0.04857733136380815
    pair_excess: 0.0034458193163849904
    structure: 0.2510462484025877
    kind: 'null'
  - name: cal-null-r57
    seed: 1056
    d_star: 0.013522766026148436
    best_single: 0.013522766026148436
    pair_excess: -0.03703083837389698
    structure: 0.4540860183798225
    kind: 'null'
  - name: cal-null-r58
    seed: 1057
    d_star: 0.06655219178574978
    best_single: 0.06655219178574978
    pair_excess: 0.036480910382425624
    structure: 0.46576695194728335
    kind: 'null'
  - name: cal-null-r59
    seed: 1058
    d_star: 0.10661560152440053
    best_single: 0.10661560152440053
    pair_excess: -0.1580201729285785
    structure: 0.4839752875554591
    kind: 'null'
  - name: cal-gnull-r01
    seed: 9000
    d_star: 0.10569247900465562
    best_single: 0.10569247900465562
    pair_excess: 0.0035885496872534173
    structure: 0.9912482695739838
    kind: generator_null
  - name: cal-gnull-r02
    seed: 9001
    d_star: 0.06623446811570977
    best_single: 0.06623446811570977
    pair_excess: 0.04209916067514996
    structure: 1.1573792243205268
    kind: generator_null
  - name: cal-gnull-r03
    seed: 9002
    d_star: 0.0502022483942286
    best_single: 0.0502022483942286
    pair_excess: 0.04368931683890798
    structure: 1.152853307556614
    kind: generator_null
  - name: cal-gnull-r04
    seed: 9003
    d_star: 0.08088426497594081
    best_single: 0.08088426497594081
    pair_excess: 0.06667953490653944
    structure: 1.1128584139957773
    kind: generator_null
  - name: cal-gnull-r05
    seed: 9004
    d_star: 0.05561501221776621
    best_single: 0.05561501221776621
    pair_excess: 0.004957469606352127
    structure: 1.0389173134399592
    kind: generator_null
  - name: cal-gnull-r06
    seed: 9005
    d_star: 0.04052715140007923
    best_single: 0.01923260366032753
    pair_excess: 0.04052715140007923
    structure: 0.8107699619843005
    kind: generator_null
  - name: cal-gnull-r07
    seed: 9006
    d_star: 0.04230181591115678
    best_single: 0.04230181591115678
    pair_excess: -0.008289719152211994
    structure: 1.053874336843073
    kind: generator_null
  - name: cal-gnull-r08
    seed: 9007
    d_star: 0.06697450093294055
    best_single: 0.06697450093294055
    pair_excess: -0.0117245822189882
    structure: 1.4744123816258012
    kind: generator_null
  - name: cal-gnull-r09
    seed: 9008
    d_star: 0.07796914935462107
    best_single: 0.04034131496737314
    pair_excess: 0.07796914935462107
    structure: 0.9227539914298517
    kind: generator_null
  - name: cal-gnull-r10
    seed: 9009
    d_star: 0.12279358803543561
    best_single: 0.12279358803543561
    pair_excess: 0.06668943513810666
    structure: 1.1265438603125926
    kind: generator_null
  - name: cal-gnull-r11
    seed: 9010
    d_star: 0.14670679090119632
    best_single: 0.14670679090119632
    pair_excess: 0.04886836516804538
    structure: 1.054207433254203
    kind: generator_null
  - name: cal-gnull-r12
    seed: 9011
    d_star: 0.03620078411623873
    best_single: 0.0318070093320979
    pair_excess: 0.03620078411623873
    structure: 0.9665874653206754
    kind: generator_null
  - name: cal-gnull-r13
    seed: 9012
    d_star: 0.09534755298502096
    best_single: 0.09534755298502096
    pair_excess: 0.01382228852240952
    structure: 1.1060010237273195
    kind: generator_null
  - name: cal-gnull-r14
    seed: 9013
    d_star: 0.12376565128223971
    best_single: 0.12376565128223971
    pair_excess: 0.06166050249889832
    structure: 1.4068386166943343
    kind: generator_null
  - name: cal-gnull-r15
    seed: 9014
    d_star: 0.04357255935299631
    best_single: 0.04357255935299631
    pair_excess: 0.027550148112521433
    structure: 1.4318553843492146
    kind: generator_null
  - name: cal-gnull-r16
    seed: 9015
    d_star: 0.060531627081116035
    best_single: 0.05411745663854772
    pair_excess: 0.060531627081116035
    structure: 1.045644697892013
    kind: generator_null
  - name: cal-gnull-r17
    seed: 9016
    d_star: 0.09707918628589784
    best_single: 0.07476783851880131
    pair_excess: 0.09707918628589784
    structure: 1.0754704438315725
    kind: generator_null
  - name: cal-gnull-r18
    seed: 9017
    d_star: 0.09500893484272688
    best_single: 0.09500893484272688
    pair_excess: 0.024883956541883245
    structure: 1.010786163192218
    kind: generator_null
  - name: cal-gnull-r19
    seed: 9018
    d_star: 0.08857370138186371
    best_single: 0.08857370138186371
    pair_excess: 0.05344506267970828
    structure: 1.1253080307902272
    kind: generator_null
  - name: cal-gnull-r20
    seed: 9019
    d_star: 0.07066492391058543
    best_single: 0.026050065693213553
    pair_excess: 0.07066492391058543
    structure: 1.0803811768507257
    kind: generator_null
landings:
  forefoot:
    reduction_threshold: 0.5473357438204733
    reduction_thresholds:
      viscera: 1.8161575448494836
      heel_pad_bottoming: 0.35865543273838957
      heel_pad_hysteresis: 0.35865543273838957
      torque_onset: 0.35865543273838957
      arm_mass: 0.35865543273838957
      cubic_coupling: 0.35865543273838957
      plate_dynamics: 0.5421979049910746
      stretch_reflex: 0.9084549273088061
      pair: 0.35865543273838957
    structure_threshold_percent: 2.872239686092418
    provenance:
      suite: 'benchmarks/diagnosis/suite.yaml: subset forefoot_calibration (null subjects
        landing forefoot first: model-made with nuisance, cases.py; generator-made,
        generated.py)'
      seeds: 1000-9019
      cases: 79
      quantile: 0.95
      why: 'each threshold at the 95 % quantile of its null statistic, the larger
        of the two kinds'': false-positive rate <= 5 % + 5 % = 10 % (union bound)
        on each kind of null'
      statistics: 'reduction: max(best single''s held-out RMS reduction, pair''s reduction
        minus the best single''s) over every refitted candidate; structure: the base''s
        held-out RMS error over the span [% of peak]'
      per_extension_method: "s_X, the extension's own null scale: the 75 % quantile\
        \ of its null reductions max(D_X, 0) (0\n    where it was not refitted), floored\
        \ at the median |D| of every null refit (an extension the nulls never move\
        \ gets the suite's typical spread);\n    c: the distribution-free 95 % order\
        \ statistic of the studentised maximum max_X D_X / s_X over\n    the nulls,\
        \ so that the rule with every tau_X keeps a new null below all of them with\n\
        \    probability >= 95 %. One threshold per candidate of the ``landing`` (model.library.CANDIDATES)."
      kinds:
        'null':
          what: model-made (the model's own output with nuisance, cases.py)
          cases: 59
          seeds: 1000-1058
          order_statistic: 'the 57-th smallest of 59: a new null exceeds it with probability
            0.050 (distribution-free), per statistic'
          reduction_threshold: 0.4769408104984436
          structure_threshold_percent: 1.1823968582257052
          reduction_thresholds:
            viscera: 0.5422237657899768
            heel_pad_bottoming: 0.35865543273838957
            heel_pad_hysteresis: 0.35865543273838957
            torque_onset: 0.35865543273838957
            arm_mass: 0.35865543273838957
            cubic_coupling: 0.35865543273838957
            plate_dynamics: 0.5421979049910746
            stretch_reflex: 0.35865543273838957
            pair: 0.35865543273838957
          per_extension:
            c: 6.131311694001026
            scale:
              viscera: 0.08843519834760599
              heel_pad_bottoming: 0.0584957103207302
              heel_pad_hysteresis: 0.0584957103207302
              torque_onset: 0.0584957103207302
              arm_mass: 0.0584957103207302
              cubic_coupling: 0.0584957103207302
              plate_dynamics: 0.08843098052274356
              stretch_reflex: 0.0584957103207302
              pair: 0.0584957103207302
            floor: 0.0584957103207302
            order_statistic: 'the 57-th smallest of 59: exceeded by a new null with
              probability 0.050'
        generator_null:
          what: generator-made (pipeline.synthetic's files through the workflow's
            adapters, generated.py)
          cases: 20
          seeds: 9000-9019
          order_statistic: 'the 20-th smallest of 20: a new null exceeds it with probability
            0.048 (distribution-free), per statistic'
          reduction_threshold: 0.5473357438204733
          structure_threshold_percent: 2.872239686092418
          reduction_thresholds:
            viscera: 1.8161575448494836
            heel_pad_bottoming: 0.24681563609091586
            heel_pad_hysteresis: 0.24681563609091586
            torque_onset: 0.24681563609091586
            arm_mass: 0.24681563609091586
            cubic_coupling: 0.24681563609091586
            plate_dynamics: 0.24681563609091586
            stretch_reflex: 0.9084549273088061
            pair: 0.24681563609091586
          per_extension:
            c: 4.042293615816633
            scale:
              viscera: 0.44928887346115737
              heel_pad_bottoming: 0.06105831479563456
              heel_pad_hysteresis: 0.06105831479563456
              torque_onset: 0.06105831479563456
              arm_mass: 0.06105831479563456
              cubic_coupling: 0.06105831479563456
              plate_dynamics: 0.06105831479563456
              stretch_reflex: 0.22473749154544725
              pair: 0.06105831479563456
            floor: 0.06105831479563456
            order_statistic: 'the 20-th smallest of 20: exceeded by a new null with
              probability 0.048'
      decision_uses: reduction_thresholds (per extension; reduction_threshold is the
        pooled one, kept for comparison), structure_threshold_percent
      regenerate: python -m benchmarks.diagnosis --subset forefoot_calibration --recalibrate
        --ranges development --out DIR && python -m benchmarks.diagnosis.calibrate
        DIR --landing forefoot --write
      null_values:
      - name: cal-ff-null-r01
        seed: 1000
        d_star: 0.29735159028237745
        best_single: 0.29735159028237745
        pair_excess: 0.03429809425571384
        structure: 0.4506322925862095
        kind: 'null'
      - name: cal-ff-null-r02
        seed: 1001
        d_star: 0.02704730128074584
        best_single: 0.02704730128074584
        pair_excess: -0.0028849166903427426
        structure: 0.3142155858085059
        kind: 'null'
      - name: cal-ff-null-r03
        seed: 1002
        d_star: 0.15352027976014804
        best_single: 0.15352027976014804
        pair_excess: -0.2523600736287057
        structure: 0.6174967776782058
        kind: 'null'
      - name: cal-ff-null-r04
        seed: 1003
        d_star: 0.11294472733179506
        best_single: 0.11294472733179506
        pair_excess: 0.09836436243901858
        structure: 0.7324832715036889
        kind: 'null'
      - name: cal-ff-null-r05
        seed: 1004
        d_star: 0.10600058207911589
        best_single: 0.10600058207911589
        pair_excess: 0.006734320754662182
        structure: 0.6917034013225917
        kind: 'null'
      - name: cal-ff-null-r06
        seed: 1005
        d_star: 0.08243331539779675
        best_single: 0.08243331539779675
        pair_excess: 0.08014093725774873
        structure: 0.5677061959649453
        kind: 'null'
      - name: cal-ff-null-r07
        seed: 1006
        d_star: 0.01831292360384329
        best_single: 0.01831292360384329
        pair_excess: -0.016805979371984026
        structure: 0.6118440926249769
        kind: 'null'
      - name: cal-ff-null-r08
        seed: 1007
        d_star: 0.07340077513974053
        best_single: 0.07340077513974053
        pair_excess: 0.03927768121496977
        structure: 0.6482352313295446
        kind: 'null'
      - name: cal-ff-null-r09
        seed: 1008
        d_star: 0.5220590923457391
        best_single: 0.5220590923457391
        pair_excess: 0.009534264177967877
        structure: 1.5409653377809938
        kind: 'null'
      - name: cal-ff-null-r10
        seed: 1009
        d_star: 0.10231982563740227
        best_single: 0.10231982563740227
        pair_excess: -0.04146234117404224
        structure: 0.49810858253682166
        kind: 'null'
      - name: cal-ff-null-r11
        seed: 1010
        d_star: 0.044187412116639346
        best_single: 0.044187412116639346
        pair_excess: 0.04074815067452098
        structure: 0.4228984526468236
        kind: 'null'
      - name: cal-ff-null-r12
        seed: 1011
        d_star: 0.11596405698472156
        best_single: 0.11596405698472156
        pair_excess: -0.046086039005324375
        structure: 0.7916866607719912
        kind: 'null'
      - name: cal-ff-null-r13
        seed: 1012
        d_star: 0.04817223048444286
        best_single: 0.04817223048444286
        pair_excess: 0.0014848236426098227
        structure: 0.5251977327060711
        kind: 'null'
      - name: cal-ff-null-r14
        seed: 1013
        d_star: 0.03015357390342388
        best_single: 0.03015357390342388
        pair_excess: 0.010786201320114763
        structure: 0.5294844642829797
        kind: 'null'
      - name: cal-ff-null-r15
        seed: 1014
        d_star: 0.4191636422351417
        best_single: 0.4191636422351417
        pair_excess: 0.020537166378062355
        structure: 1.0602994605839753
        kind: 'null'
      - name: cal-ff-null-r16
        seed: 1015
        d_star: 0.283515012454044
        best_single: 0.283515012454044
        pair_excess: 0.13244420017448977
        structure: 0.7037294352763164
        kind: 'null'
      - name: cal-ff-null-r17
        seed: 1016
        d_star: 0.021395760492916138
        best_single: 0.021395760492916138
        pair_excess: 0.0
        structure: 0.5718956461277138
        kind: 'null'
      - name: cal-ff-null-r18
        seed: 1017
        d_star: 0.023572688750464588
        best_single: 0.023572688750464588
        pair_excess: -0.027001217503828556
        structure: 0.60283229417101
        kind: 'null'
      - name: cal-ff-null-r19
        seed: 1018
        d_star: 0.18982086370154394
        best_single: 0.18982086370154394
        pair_excess: 0.10289922326377088
        structure: 0.3805266003724234
        kind: 'null'
      - name: cal-ff-null-r20
        seed: 1019
        d_star: 0.1021426629316019
        best_single: 0.1021426629316019
        pair_excess: 0.012088256531955
        structure: 0.7452023697635679
        kind: 'null'
      - name: cal-ff-null-r21
        seed: 1020
        d_star: 0.0
        best_single: -0.0034925141726067643
        pair_excess: 0.0
        structure: 0.9146864840383544
        kind: 'null'
      - name: cal-ff-null-r22
        seed: 1021
        d_star: 0.4769408104984436
        best_single: 0.4769408104984436
        pair_excess: 0.053936789619018155
        structure: 0.9575192624271289
        kind: 'null'
      - name: cal-ff-null-r23
        seed: 1022
        d_star: 0.06431583015968756
        best_single: 0.06431583015968756
        pair_excess: 0.020639376201678328
        structure: 0.8644850242419914
        kind: 'null'
      - name: cal-ff-null-r24
        seed: 1023
        d_star: 0.15405114016082688
        best_single: 0.15405114016082688
        pair_excess: 0.04187028807380333
        structure: 0.45321570626175867
        kind: 'null'
      - name: cal-ff-null-r25
        seed: 1024
        d_star: 0.05400504615591495
        best_single: 0.05400504615591495
        pair_excess: -0.04754276613979547
        structure: 0.16374193488471467
        kind: 'null'
      - name: cal-ff-null-r26
        seed: 1025
        d_star: 0.195799050652828
        best_single: 0.195799050652828
        pair_excess: 0.0
        structure: 0.444546410246933
        kind: 'null'
      - name: cal-ff-null-r27
        seed: 1026
        d_star: 0.14369015957922593
        best_single: 0.14369015957922593
        pair_excess: -0.022335038217727754
        structure: 0.3026485063307195
        kind: 'null'
      - name: cal-ff-null-r28
        seed: 1027
        d_star: 0.34211231510965656
        best_single: 0.34211231510965656
        pair_excess: 0.005116257767361576
        structure: 0.7786151547459306
        kind: 'null'
      - name: cal-ff-null-r29
        seed: 1028
        d_star: 0.07717556033963202
        best_single: 0.07717556033963202
        pair_excess: -0.3188599796374445
        structure: 0.3160061182342946
        kind: 'null'
      - name: cal-ff-null-r30
        seed: 1029
        d_star: 0.42033096535312797
        best_single: 0.42033096535312797
        pair_excess: -0.026350269678500737
        structure: 1.4092021779495665
        kind: 'null'
      - name: cal-ff-null-r31
        seed: 1030
        d_star: 0.0231726405654189
        best_single: 0.0231726405654189
        pair_excess: -0.001569037606103163
        structure: 0.3900832118071372
        kind: 'null'
      - name: cal-ff-null-r32
        seed: 1031
        d_star: 0.2641227193524015
        best_single: 0.2641227193524015
        pair_excess: 0.1426305378094821
        structure: 0.7375941536792888
        kind: 'null'
      - name: cal-ff-null-r33
        seed: 1032
        d_star: 0.09172968881829358
        best_single: 0.09172968881829358
        pair_excess: -0.009498964686445732
        structure: 0.8536694793860031
        kind: 'null'
      - name: cal-ff-null-r34
        seed: 1033
        d_star: 0.13514545305737824
        best_single: 0.13514545305737824
        pair_excess: -0.06044034698241141
        structure: 0.9331507369288492
        kind: 'null'
      - name: cal-ff-null-r35
        seed: 1034
        d_star: 0.1190635849012397
        best_single: 0.1190635849012397
        pair_excess: -0.04223608262252254
        structure: 0.7471694556329265
        kind: 'null'
      - name: cal-ff-null-r36
        seed: 1035
        d_star: 0.16252545057606038
        best_single: 0.16252545057606038
        pair_excess: 0.009190116246475255
        structure: 0.7553723256899597
        kind: 'null'
      - name: cal-ff-null-r37
        seed: 1036
        d_star: 0.1366468862888609
        best_single: 0.1366468862888609
        pair_excess: -0.017221964860040573
        structure: 0.8117426504375564
        kind: 'null'
      - name: cal-ff-null-r38
        seed: 1037
        d_star: 0.030938894264678996
        best_single: 0.030938894264678996
        pair_excess: 0.001025880476056562
        structure: 0.5038360826382596
        kind: 'null'
      - name: cal-ff-null-r39
        seed: 1038
        d_star: 0.15654845786005822
        best_single: 0.15654845786005822
        pair_excess: 0.09020627969951656
        structure: 0.46280725745183493
        kind: 'null'
      - name: cal-ff-null-r40
        seed: 1039
        d_star: 0.14624182198143443
        best_single: 0.08919353845465994
        pair_excess: 0.14624182198143443
        structure: 0.3998637677280968
        kind: 'null'
      - name: cal-ff-null-r41
        seed: 1040
        d_star: 0.23515535857394787
        best_single: 0.23515535857394787
        pair_excess: -0.13299218501964727
        structure: 0.9172750015989226
        kind: 'null'
      - name: cal-ff-null-r42
        seed: 1041
        d_star: 0.4384017848107681
        best_single: 0.4384017848107681
        pair_excess: 0.09716169053255597
        structure: 0.6361803976784376
        kind: 'null'
      - name: cal-ff-null-r43
        seed: 1042
        d_star: 0.14842729611019634
        best_single: 0.14842729611019634
        pair_excess: 0.031337029586853915
        structure: 0.28842782039809495
        kind: 'null'
      - name: cal-ff-null-r44
        seed: 1043
        d_star: 0.19494254801455446
        best_single: 0.19494254801455446
        pair_excess: -0.00012946814537040385
        structure: 0.7519408196133367
        kind: 'null'
      - name: cal-ff-null-r45
        seed: 1044
        d_star: 0.5421979049910746
        best_single: 0.5421979049910746
        pair_excess: 0.0
        structure: 0.9713605215023249
        kind: 'null'
      - name: cal-ff-null-r46
        seed: 1045
        d_star: 0.0
        best_single: -0.0063556755284746025
        pair_excess: -0.0512073265310653
        structure: 0.48987144191324866
        kind: 'null'
      - name: cal-ff-null-r47
        seed: 1046
        d_star: 0.28135765074641417
        best_single: 0.28135765074641417
        pair_excess: -0.15543899378323844
        structure: 0.558793185356745
        kind: 'null'
      - name: cal-ff-null-r48
        seed: 1047
        d_star: 0.0
        best_single: -0.003094185250474668
        pair_excess: 0.0
        structure: 0.5789900435283144
        kind: 'null'
      - name: cal-ff-null-r49
        seed: 1048
        d_star: 0.05547231774442585
        best_single: 0.05547231774442585
        pair_excess: -0.002588834889194813
        structure: 0.6229416012059781
        kind: 'null'
      - name: cal-ff-null-r50
        seed: 1049
        d_star: 0.11158826329494076
        best_single: 0.11158826329494076
        pair_excess: -0.042754950466106334
        structure: 0.37599907082083645
        kind: 'null'
      - name: cal-ff-null-r51
        seed: 1050
        d_star: 0.16770445076880913
        best_single: 0.1649636369317431
        pair_excess: 0.16770445076880913
        structure: 1.1823968582257052
        kind: 'null'
      - name: cal-ff-null-r52
        seed: 1051
        d_star: 0.1959060857534145
        best_single: 0.1959060857534145
        pair_excess: 0.04300798642174919
        structure: 0.7877537155863319
        kind: 'null'
      - name: cal-ff-null-r53
        seed: 1052
        d_star: 0.1868334814451882
        best_single: 0.1868334814451882
        pair_excess: -0.10050275520875551
        structure: 0.5893178810447031
        kind: 'null'
      - name: cal-ff-null-r54
        seed: 1053
        d_star: 0.0584957103207302
        best_single: 0.0584957103207302
        pair_excess: 0.026876605593150082
        structure: 0.6205471571336396
        kind: 'null'
      - name: cal-ff-null-r55
        seed: 1054
        d_star: 0.09442864564769038
        best_single: 0.09442864564769038
        pair_excess: 0.0
        structure: 0.4502254981447131
        kind: 'null'
      - name: cal-ff-null-r56
        seed: 1055
        d_star: 0.11058147779155592
        best_single: 0.11058147779155592
        pair_excess: -0.07865829984873951
        structure: 0.4043727031009145
        kind: 'null'
      - name: cal-ff-null-r57
        seed: 1056
        d_star: 0.05351993950344924
        best_single: 0.05351993950344924
        pair_excess: -0.02024889785514883
        structure: 0.43042491043725434
        kind: 'null'
      - name: cal-ff-null-r58
        seed: 1057
        d_star: 0.23186251510781974
        best_single: 0.23186251510781974
        pair_excess: -0.07555494197027834
        structure: 0.4792828443839652
        kind: 'null'
      - name: cal-ff-null-r59
        seed: 1058
        d_star: 0.23196606477329984
        best_single: 0.23196606477329984
        pair_excess: 0.02370456430218204
        structure: 0.762860968212162
        kind: 'null'
      - name: cal-ff-gnull-r01
        seed: 9000
        d_star: 0.4596610108803565
        best_single: 0.4596610108803565
        pair_excess: 0.008908824987159392
        structure: 2.3745460942303476
        kind: generator_null
      - name: cal-ff-gnull-r02
        seed: 9001
        d_star: 0.2516888660363067
        best_single: 0.2516888660363067
        pair_excess: 0.14228996847864706
        structure: 2.3832757956039865
        kind: generator_null
      - name: cal-ff-gnull-r03
        seed: 9002
        d_star: 0.5473357438204733
        best_single: 0.5473357438204733
        pair_excess: -0.006146206813115174
        structure: 2.7880225699340837
        kind: generator_null
      - name: cal-ff-gnull-r04
        seed: 9003
        d_star: 0.23970273595717428
        best_single: 0.23970273595717428
        pair_excess: 0.18146055503562142
        structure: 2.2649371574388977
        kind: generator_null
      - name: cal-ff-gnull-r05
        seed: 9004
        d_star: 0.24516340138880777
        best_single: 0.24516340138880777
        pair_excess: 0.023430832306200355
        structure: 2.1914517569622696
        kind: generator_null
      - name: cal-ff-gnull-r06
        seed: 9005
        d_star: 0.4458314943214243
        best_single: 0.4458314943214243
        pair_excess: 0.03318731445146628
        structure: 2.4957583715322897
        kind: generator_null
      - name: cal-ff-gnull-r07
        seed: 9006
        d_star: 0.5367132956337772
        best_single: 0.5367132956337772
        pair_excess: 0.008277937415327785
        structure: 2.64493654943446
        kind: generator_null
      - name: cal-ff-gnull-r08
        seed: 9007
        d_star: 0.16046310819581622
        best_single: 0.15663938102341968
        pair_excess: 0.16046310819581622
        structure: 2.773448361014508
        kind: generator_null
      - name: cal-ff-gnull-r09
        seed: 9008
        d_star: 0.24462192920120474
        best_single: 0.059202660403601115
        pair_excess: 0.24462192920120474
        structure: 1.9793703557305933
        kind: generator_null
      - name: cal-ff-gnull-r10
        seed: 9009
        d_star: 0.00905744730205571
        best_single: 0.00905744730205571
        pair_excess: -0.020124617339979167
        structure: 2.0222882755631137
        kind: generator_null
      - name: cal-ff-gnull-r11
        seed: 9010
        d_star: 0.2122302142357103
        best_single: 0.2122302142357103
        pair_excess: 0.005029930547451822
        structure: 1.8218500543393028
        kind: generator_null
      - name: cal-ff-gnull-r12
        seed: 9011
        d_star: 0.3259011728268717
        best_single: 0.3259011728268717
        pair_excess: 0.015478520358983339
        structure: 2.2481014281808025
        kind: generator_null
      - name: cal-ff-gnull-r13
        seed: 9012
        d_star: 0.26960233256293986
        best_single: 0.26960233256293986
        pair_excess: -0.08657602423716448
        structure: 2.271958982603645
        kind: generator_null
      - name: cal-ff-gnull-r14
        seed: 9013
        d_star: 0.11563006639039608
        best_single: 0.11563006639039608
        pair_excess: 0.01634629251918196
        structure: 2.4660849361020536
        kind: generator_null
      - name: cal-ff-gnull-r15
        seed: 9014
        d_star: 0.062913969187668
        best_single: 0.062913969187668
        pair_excess: -0.02543743157663747
        structure: 1.8326602144668058
        kind: generator_null
      - name: cal-ff-gnull-r16
        seed: 9015
        d_star: 0.4161622297163068
        best_single: 0.4161622297163068
        pair_excess: -0.001966744104465623
        structure: 2.291917882798244
        kind: generator_null
      - name: cal-ff-gnull-r17
        seed: 9016
        d_star: 0.2620859474603693
        best_single: 0.2620859474603693
        pair_excess: 0.014510835724818816
        structure: 2.530032123072626
        kind: generator_null
      - name: cal-ff-gnull-r18
        seed: 9017
        d_star: 0.207138426622835
        best_single: 0.207138426622835
        pair_excess: 0.044744815900135126
        structure: 2.0937511462975102
        kind: generator_null
      - name: cal-ff-gnull-r19
        seed: 9018
        d_star: 0.5019597062073851
        best_single: 0.5019597062073851
        pair_excess: 0.026016806741161025
        structure: 2.872239686092418
        kind: generator_null
      - name: cal-ff-gnull-r20
        seed: 9019
        d_star: 0.5104511548035915
        best_single: 0.5104511548035915
        pair_excess: -0.2009190923358517
        structure: 2.8506769629364195
        kind: generator_null
