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
    reduction_threshold: 0.5389723831271744
    reduction_thresholds:
      viscera: 1.5970447556341267
      heel_pad_bottoming: 0.34456832493675993
      heel_pad_hysteresis: 0.34456832493675993
      torque_onset: 0.34456832493675993
      arm_mass: 0.34456832493675993
      cubic_coupling: 0.34456832493675993
      plate_dynamics: 0.5739335784326999
      stretch_reflex: 0.7771207346317969
      pair: 0.34456832493675993
    structure_threshold_percent: 2.8693882179664567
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
          reduction_threshold: 0.4749991302880876
          structure_threshold_percent: 1.1832796047272425
          reduction_thresholds:
            viscera: 0.4999230794980934
            heel_pad_bottoming: 0.34456832493675993
            heel_pad_hysteresis: 0.34456832493675993
            torque_onset: 0.34456832493675993
            arm_mass: 0.34456832493675993
            cubic_coupling: 0.34456832493675993
            plate_dynamics: 0.5739335784326999
            stretch_reflex: 0.34456832493675993
            pair: 0.34456832493675993
          per_extension:
            c: 5.719384043189795
            scale:
              viscera: 0.08740855234111505
              heel_pad_bottoming: 0.06024570519041217
              heel_pad_hysteresis: 0.06024570519041217
              torque_onset: 0.06024570519041217
              arm_mass: 0.06024570519041217
              cubic_coupling: 0.06024570519041217
              plate_dynamics: 0.10034884422844381
              stretch_reflex: 0.06024570519041217
              pair: 0.06024570519041217
            floor: 0.06024570519041217
            order_statistic: 'the 57-th smallest of 59: exceeded by a new null with
              probability 0.050'
        generator_null:
          what: generator-made (pipeline.synthetic's files through the workflow's
            adapters, generated.py)
          cases: 20
          seeds: 9000-9019
          order_statistic: 'the 20-th smallest of 20: a new null exceeds it with probability
            0.048 (distribution-free), per statistic'
          reduction_threshold: 0.5389723831271744
          structure_threshold_percent: 2.8693882179664567
          reduction_thresholds:
            viscera: 1.5970447556341267
            heel_pad_bottoming: 0.24325574293589458
            heel_pad_hysteresis: 0.24325574293589458
            torque_onset: 0.24325574293589458
            arm_mass: 0.24325574293589458
            cubic_coupling: 0.24325574293589458
            plate_dynamics: 0.24325574293589458
            stretch_reflex: 0.7771207346317969
            pair: 0.24325574293589458
          per_extension:
            c: 3.55086765787761
            scale:
              viscera: 0.4497618355590016
              heel_pad_bottoming: 0.06850600089142467
              heel_pad_hysteresis: 0.06850600089142467
              torque_onset: 0.06850600089142467
              arm_mass: 0.06850600089142467
              cubic_coupling: 0.06850600089142467
              plate_dynamics: 0.06850600089142467
              stretch_reflex: 0.21885375899824155
              pair: 0.06850600089142467
            floor: 0.06850600089142467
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
        d_star: 0.29948876559838955
        best_single: 0.29948876559838955
        pair_excess: 0.03209174780415569
        structure: 0.450864781652647
        kind: 'null'
      - name: cal-ff-null-r02
        seed: 1001
        d_star: 0.027274640031899278
        best_single: 0.027274640031899278
        pair_excess: 0.0015254695161749376
        structure: 0.3135209204688412
        kind: 'null'
      - name: cal-ff-null-r03
        seed: 1002
        d_star: 0.1542954254598924
        best_single: 0.1542954254598924
        pair_excess: -0.2503823037182823
        structure: 0.6185840818603869
        kind: 'null'
      - name: cal-ff-null-r04
        seed: 1003
        d_star: 0.10633327558966599
        best_single: 0.10633327558966599
        pair_excess: 0.10438470531197741
        structure: 0.7326166739056068
        kind: 'null'
      - name: cal-ff-null-r05
        seed: 1004
        d_star: 0.10626195679113315
        best_single: 0.10626195679113315
        pair_excess: 0.00815381658058878
        structure: 0.6921535308481218
        kind: 'null'
      - name: cal-ff-null-r06
        seed: 1005
        d_star: 0.08322685967953258
        best_single: 0.08322685967953258
        pair_excess: 0.07975084032637958
        structure: 0.5682037288618917
        kind: 'null'
      - name: cal-ff-null-r07
        seed: 1006
        d_star: 0.05729175283402621
        best_single: 0.0031111976835120903
        pair_excess: 0.05729175283402621
        structure: 0.6119409940165812
        kind: 'null'
      - name: cal-ff-null-r08
        seed: 1007
        d_star: 0.0672708413991896
        best_single: 0.0672708413991896
        pair_excess: 0.04042898549487073
        structure: 0.6475754613482937
        kind: 'null'
      - name: cal-ff-null-r09
        seed: 1008
        d_star: 0.4994754020964032
        best_single: 0.4994754020964032
        pair_excess: 0.031001735257551122
        structure: 1.541050779768137
        kind: 'null'
      - name: cal-ff-null-r10
        seed: 1009
        d_star: 0.10624218799394514
        best_single: 0.10624218799394514
        pair_excess: -0.041603504642062084
        structure: 0.5001760068947676
        kind: 'null'
      - name: cal-ff-null-r11
        seed: 1010
        d_star: 0.045824592779395656
        best_single: 0.045824592779395656
        pair_excess: 0.014852058729069362
        structure: 0.42357654601275807
        kind: 'null'
      - name: cal-ff-null-r12
        seed: 1011
        d_star: 0.1193273571060316
        best_single: 0.1193273571060316
        pair_excess: -0.04722490602456897
        structure: 0.792970434835758
        kind: 'null'
      - name: cal-ff-null-r13
        seed: 1012
        d_star: 0.048138037884540075
        best_single: 0.048138037884540075
        pair_excess: 0.0002414784022830574
        structure: 0.5250379584711422
        kind: 'null'
      - name: cal-ff-null-r14
        seed: 1013
        d_star: 0.021065848393347353
        best_single: 0.01926210492305247
        pair_excess: 0.021065848393347353
        structure: 0.5293580064099357
        kind: 'null'
      - name: cal-ff-null-r15
        seed: 1014
        d_star: 0.41675494140347924
        best_single: 0.41675494140347924
        pair_excess: 0.019805676610583633
        structure: 1.0590213278331801
        kind: 'null'
      - name: cal-ff-null-r16
        seed: 1015
        d_star: 0.28393568714725803
        best_single: 0.28393568714725803
        pair_excess: 0.13284250196986913
        structure: 0.7041074419108071
        kind: 'null'
      - name: cal-ff-null-r17
        seed: 1016
        d_star: 0.01926242791849253
        best_single: 0.01926242791849253
        pair_excess: 0.0
        structure: 0.5723835383356851
        kind: 'null'
      - name: cal-ff-null-r18
        seed: 1017
        d_star: 0.02319766126987355
        best_single: 0.02319766126987355
        pair_excess: -0.025932930771966567
        structure: 0.6032809319713943
        kind: 'null'
      - name: cal-ff-null-r19
        seed: 1018
        d_star: 0.19372894684160968
        best_single: 0.19372894684160968
        pair_excess: 0.09498895979794553
        structure: 0.3799741251308761
        kind: 'null'
      - name: cal-ff-null-r20
        seed: 1019
        d_star: 0.10185952923402475
        best_single: 0.10185952923402475
        pair_excess: 0.013476123661123385
        structure: 0.7453126924818899
        kind: 'null'
      - name: cal-ff-null-r21
        seed: 1020
        d_star: 0.00506998602198705
        best_single: 0.00506998602198705
        pair_excess: -0.009490339842327722
        structure: 0.9144954957060493
        kind: 'null'
      - name: cal-ff-null-r22
        seed: 1021
        d_star: 0.4749991302880876
        best_single: 0.4749991302880876
        pair_excess: 0.059711040626258205
        structure: 0.9544937744382942
        kind: 'null'
      - name: cal-ff-null-r23
        seed: 1022
        d_star: 0.062765074363334
        best_single: 0.062765074363334
        pair_excess: 0.01963910881793751
        structure: 0.8624786701852654
        kind: 'null'
      - name: cal-ff-null-r24
        seed: 1023
        d_star: 0.1547870359250263
        best_single: 0.1547870359250263
        pair_excess: 0.04128425099993871
        structure: 0.4532849273440888
        kind: 'null'
      - name: cal-ff-null-r25
        seed: 1024
        d_star: 0.05634882344500736
        best_single: 0.05634882344500736
        pair_excess: -0.04619705916803596
        structure: 0.164169841774743
        kind: 'null'
      - name: cal-ff-null-r26
        seed: 1025
        d_star: 0.19591483130376075
        best_single: 0.19591483130376075
        pair_excess: 0.0
        structure: 0.44351729974539283
        kind: 'null'
      - name: cal-ff-null-r27
        seed: 1026
        d_star: 0.14566094739758995
        best_single: 0.14566094739758995
        pair_excess: -0.030417670508120165
        structure: 0.3030134021389507
        kind: 'null'
      - name: cal-ff-null-r28
        seed: 1027
        d_star: 0.34456832493675993
        best_single: 0.34456832493675993
        pair_excess: 0.006072986830318761
        structure: 0.7795165849479189
        kind: 'null'
      - name: cal-ff-null-r29
        seed: 1028
        d_star: 0.07711375939268461
        best_single: 0.07711375939268461
        pair_excess: -0.32071425082227545
        structure: 0.3158500100506881
        kind: 'null'
      - name: cal-ff-null-r30
        seed: 1029
        d_star: 0.41986526293840387
        best_single: 0.41986526293840387
        pair_excess: -0.02462535671061883
        structure: 1.4088049819209778
        kind: 'null'
      - name: cal-ff-null-r31
        seed: 1030
        d_star: 0.023904134977990155
        best_single: 0.023904134977990155
        pair_excess: -0.00417578124920337
        structure: 0.39032922132803416
        kind: 'null'
      - name: cal-ff-null-r32
        seed: 1031
        d_star: 0.26438175623750104
        best_single: 0.26438175623750104
        pair_excess: 0.14271925575714062
        structure: 0.7378644847101384
        kind: 'null'
      - name: cal-ff-null-r33
        seed: 1032
        d_star: 0.091291614176358
        best_single: 0.091291614176358
        pair_excess: -0.011137977764717921
        structure: 0.8539882151953606
        kind: 'null'
      - name: cal-ff-null-r34
        seed: 1033
        d_star: 0.1357997162096939
        best_single: 0.1357997162096939
        pair_excess: -0.06243031255383025
        structure: 0.933135064004702
        kind: 'null'
      - name: cal-ff-null-r35
        seed: 1034
        d_star: 0.11913563108110192
        best_single: 0.11913563108110192
        pair_excess: -0.04222879446628702
        structure: 0.7464936752377371
        kind: 'null'
      - name: cal-ff-null-r36
        seed: 1035
        d_star: 0.16214716004720064
        best_single: 0.16214716004720064
        pair_excess: 0.009775737351133684
        structure: 0.7551877461573652
        kind: 'null'
      - name: cal-ff-null-r37
        seed: 1036
        d_star: 0.1358673968922839
        best_single: 0.1358673968922839
        pair_excess: -0.023190944005228586
        structure: 0.8118519728137598
        kind: 'null'
      - name: cal-ff-null-r38
        seed: 1037
        d_star: 0.030364038772609847
        best_single: 0.030364038772609847
        pair_excess: -0.0005140566287873405
        structure: 0.5032592853361988
        kind: 'null'
      - name: cal-ff-null-r39
        seed: 1038
        d_star: 0.1597239419724057
        best_single: 0.1597239419724057
        pair_excess: 0.08788877643818582
        structure: 0.46234603654881495
        kind: 'null'
      - name: cal-ff-null-r40
        seed: 1039
        d_star: 0.1389654976946213
        best_single: 0.09328961820934145
        pair_excess: 0.1389654976946213
        structure: 0.4001856971244231
        kind: 'null'
      - name: cal-ff-null-r41
        seed: 1040
        d_star: 0.23461908323124447
        best_single: 0.23461908323124447
        pair_excess: -0.13106065549490908
        structure: 0.9165442581819501
        kind: 'null'
      - name: cal-ff-null-r42
        seed: 1041
        d_star: 0.44601635994092215
        best_single: 0.44601635994092215
        pair_excess: 0.09529379157268925
        structure: 0.6443964112634806
        kind: 'null'
      - name: cal-ff-null-r43
        seed: 1042
        d_star: 0.1481239298090914
        best_single: 0.1481239298090914
        pair_excess: 0.031210468856346485
        structure: 0.2883192124864154
        kind: 'null'
      - name: cal-ff-null-r44
        seed: 1043
        d_star: 0.19612167445986473
        best_single: 0.19612167445986473
        pair_excess: 0.0018659369013807048
        structure: 0.7629754925891628
        kind: 'null'
      - name: cal-ff-null-r45
        seed: 1044
        d_star: 0.541828727015536
        best_single: 0.541828727015536
        pair_excess: 0.0
        structure: 0.9710855609481757
        kind: 'null'
      - name: cal-ff-null-r46
        seed: 1045
        d_star: 0.0
        best_single: -0.006618279582961906
        pair_excess: -0.05338495020669254
        structure: 0.4898417223450007
        kind: 'null'
      - name: cal-ff-null-r47
        seed: 1046
        d_star: 0.28076542633806134
        best_single: 0.28076542633806134
        pair_excess: -0.15642615314183328
        structure: 0.5578499903698734
        kind: 'null'
      - name: cal-ff-null-r48
        seed: 1047
        d_star: 0.0
        best_single: -0.0071391810648939735
        pair_excess: 0.0
        structure: 0.5777666864506044
        kind: 'null'
      - name: cal-ff-null-r49
        seed: 1048
        d_star: 0.056032614842003614
        best_single: 0.056032614842003614
        pair_excess: -0.0031760133583456085
        structure: 0.6233861328234209
        kind: 'null'
      - name: cal-ff-null-r50
        seed: 1049
        d_star: 0.09710745509663621
        best_single: 0.09710745509663621
        pair_excess: -0.03850908635562644
        structure: 0.37604572283665955
        kind: 'null'
      - name: cal-ff-null-r51
        seed: 1050
        d_star: 0.1658789259142477
        best_single: 0.1658789259142477
        pair_excess: 0.16428865106698742
        structure: 1.1832796047272425
        kind: 'null'
      - name: cal-ff-null-r52
        seed: 1051
        d_star: 0.19634027928921183
        best_single: 0.19634027928921183
        pair_excess: 0.043646656413918294
        structure: 0.7875042357082749
        kind: 'null'
      - name: cal-ff-null-r53
        seed: 1052
        d_star: 0.18705578823262747
        best_single: 0.18705578823262747
        pair_excess: -0.10105065248213074
        structure: 0.5895944696317936
        kind: 'null'
      - name: cal-ff-null-r54
        seed: 1053
        d_star: 0.06226409205794825
        best_single: 0.06226409205794825
        pair_excess: 0.028720460829800287
        structure: 0.6226669658326747
        kind: 'null'
      - name: cal-ff-null-r55
        seed: 1054
        d_star: 0.09436441286722164
        best_single: 0.09436441286722164
        pair_excess: 0.0
        structure: 0.4500337019353182
        kind: 'null'
      - name: cal-ff-null-r56
        seed: 1055
        d_star: 0.11193429885866546
        best_single: 0.11193429885866546
        pair_excess: -0.07824147303501394
        structure: 0.40481160939253236
        kind: 'null'
      - name: cal-ff-null-r57
        seed: 1056
        d_star: 0.052079403573915495
        best_single: 0.052079403573915495
        pair_excess: -0.01965568282096186
        structure: 0.4297942419213703
        kind: 'null'
      - name: cal-ff-null-r58
        seed: 1057
        d_star: 0.23425023300345738
        best_single: 0.23425023300345738
        pair_excess: -0.0757875521269723
        structure: 0.47945016238260113
        kind: 'null'
      - name: cal-ff-null-r59
        seed: 1058
        d_star: 0.32220796916292693
        best_single: 0.32220796916292693
        pair_excess: 0.02728253893311483
        structure: 0.7634938472626249
        kind: 'null'
      - name: cal-ff-gnull-r01
        seed: 9000
        d_star: 0.4605507152865004
        best_single: 0.4605507152865004
        pair_excess: 0.00999224650175734
        structure: 2.3791759846690677
        kind: generator_null
      - name: cal-ff-gnull-r02
        seed: 9001
        d_star: 0.25063782071347396
        best_single: 0.25063782071347396
        pair_excess: 0.19699337906275827
        structure: 2.3841216201179787
        kind: generator_null
      - name: cal-ff-gnull-r03
        seed: 9002
        d_star: 0.5052946442759795
        best_single: 0.5052946442759795
        pair_excess: -0.005409691514055237
        structure: 2.5507144262629513
        kind: generator_null
      - name: cal-ff-gnull-r04
        seed: 9003
        d_star: 0.2402979420238639
        best_single: 0.2402979420238639
        pair_excess: 0.18079638711234702
        structure: 2.263700107369175
        kind: generator_null
      - name: cal-ff-gnull-r05
        seed: 9004
        d_star: 0.24552658314368292
        best_single: 0.24552658314368292
        pair_excess: 0.024466874010968365
        structure: 2.1894402607156143
        kind: generator_null
      - name: cal-ff-gnull-r06
        seed: 9005
        d_star: 0.4461655423165021
        best_single: 0.4461655423165021
        pair_excess: 0.03192183475338839
        structure: 2.4929519630542982
        kind: generator_null
      - name: cal-ff-gnull-r07
        seed: 9006
        d_star: 0.5389723831271744
        best_single: 0.5389723831271744
        pair_excess: 0.007701288946831308
        structure: 2.65635125835107
        kind: generator_null
      - name: cal-ff-gnull-r08
        seed: 9007
        d_star: 0.15560168215074444
        best_single: 0.15560168215074444
        pair_excess: 0.14120310155637983
        structure: 2.7735190395610525
        kind: generator_null
      - name: cal-ff-gnull-r09
        seed: 9008
        d_star: 0.17538447493967702
        best_single: 0.06549195659130735
        pair_excess: 0.17538447493967702
        structure: 1.9963090405453752
        kind: generator_null
      - name: cal-ff-gnull-r10
        seed: 9009
        d_star: 0.008546309843659894
        best_single: 0.008546309843659894
        pair_excess: -0.021869471830355036
        structure: 2.020502015171749
        kind: generator_null
      - name: cal-ff-gnull-r11
        seed: 9010
        d_star: 0.21542986557153987
        best_single: 0.21542986557153987
        pair_excess: -0.002014795381891643
        structure: 1.8232427683432024
        kind: generator_null
      - name: cal-ff-gnull-r12
        seed: 9011
        d_star: 0.08462892155156476
        best_single: -0.009372922601810885
        pair_excess: 0.08462892155156476
        structure: 2.15487761028773
        kind: generator_null
      - name: cal-ff-gnull-r13
        seed: 9012
        d_star: 0.268707134600648
        best_single: 0.268707134600648
        pair_excess: -0.07256548322847334
        structure: 2.2729412813962115
        kind: generator_null
      - name: cal-ff-gnull-r14
        seed: 9013
        d_star: 0.11648775047004467
        best_single: 0.11648775047004467
        pair_excess: 0.01421446446352903
        structure: 2.4678142012602784
        kind: generator_null
      - name: cal-ff-gnull-r15
        seed: 9014
        d_star: 0.0642534471280638
        best_single: 0.0642534471280638
        pair_excess: -0.011270256289375724
        structure: 1.8329027018483253
        kind: generator_null
      - name: cal-ff-gnull-r16
        seed: 9015
        d_star: 0.414789627060545
        best_single: 0.414789627060545
        pair_excess: -0.0020217694856583535
        structure: 2.2899127226790315
        kind: generator_null
      - name: cal-ff-gnull-r17
        seed: 9016
        d_star: 0.26126937181642107
        best_single: 0.26126937181642107
        pair_excess: 0.015260700446724229
        structure: 2.530548123331448
        kind: generator_null
      - name: cal-ff-gnull-r18
        seed: 9017
        d_star: 0.2064841817422508
        best_single: 0.2064841817422508
        pair_excess: 0.045989224842736265
        structure: 2.0924491834527563
        kind: generator_null
      - name: cal-ff-gnull-r19
        seed: 9018
        d_star: 0.4994609902148369
        best_single: 0.4994609902148369
        pair_excess: 0.029520325958705684
        structure: 2.8693882179664567
        kind: generator_null
      - name: cal-ff-gnull-r20
        seed: 9019
        d_star: 0.5104154042946311
        best_single: 0.5104154042946311
        pair_excess: -0.2042943019857837
        structure: 2.8468061771570152
        kind: generator_null
