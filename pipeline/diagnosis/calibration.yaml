# Diagnosis thresholds, derived from simulation (never tuned to the scored cases):
# written by python -m benchmarks.diagnosis.calibrate; docs/diagnosis.md, "Thresholds".
reduction_threshold: 0.581665658798284
reduction_thresholds:
  viscera: 0.22350850075866568
  heel_pad_bottoming: 0.22350850075866568
  heel_pad_hysteresis: 0.3148793559581779
  torque_onset: 0.22350850075866568
  arm_mass: 0.22350850075866568
  cubic_coupling: 0.22350850075866568
  plate_dynamics: 0.8382440902077646
  pair: 0.22350850075866568
structure_threshold_percent: 1.4746520206913905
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
    \ >= 95 %. One threshold per candidate of the ``landing`` (model.library.CANDIDATES)."
  kinds:
    'null':
      what: model-made (the model's own output with nuisance, cases.py)
      cases: 59
      seeds: 1000-1058
      order_statistic: 'the 57-th smallest of 59: a new null exceeds it with probability
        0.050 (distribution-free), per statistic'
      reduction_threshold: 0.581665658798284
      structure_threshold_percent: 1.1795586322381553
      reduction_thresholds:
        viscera: 0.22350850075866568
        heel_pad_bottoming: 0.22350850075866568
        heel_pad_hysteresis: 0.3148793559581779
        torque_onset: 0.22350850075866568
        arm_mass: 0.22350850075866568
        cubic_coupling: 0.22350850075866568
        plate_dynamics: 0.8382440902077646
        pair: 0.22350850075866568
      per_extension:
        c: 3.6745668465306336
        scale:
          viscera: 0.060825808889472976
          heel_pad_bottoming: 0.060825808889472976
          heel_pad_hysteresis: 0.08569155742954393
          torque_onset: 0.060825808889472976
          arm_mass: 0.060825808889472976
          cubic_coupling: 0.060825808889472976
          plate_dynamics: 0.22812051738811018
          pair: 0.060825808889472976
        floor: 0.060825808889472976
        order_statistic: 'the 57-th smallest of 59: exceeded by a new null with probability
          0.050'
    generator_null:
      what: generator-made (pipeline.synthetic's files through the workflow's adapters,
        generated.py)
      cases: 20
      seeds: 9000-9019
      order_statistic: 'the 20-th smallest of 20: a new null exceeds it with probability
        0.048 (distribution-free), per statistic'
      reduction_threshold: 0.1413777300275385
      structure_threshold_percent: 1.4746520206913905
      reduction_thresholds:
        viscera: 0.15925393600983417
        heel_pad_bottoming: 0.10916441791108622
        heel_pad_hysteresis: 0.14903231044742418
        torque_onset: 0.10916441791108622
        arm_mass: 0.10916441791108622
        cubic_coupling: 0.10916441791108622
        plate_dynamics: 0.10916441791108622
        pair: 0.1271419137703876
      per_extension:
        c: 2.4385717914280107
        scale:
          viscera: 0.06530623234863886
          heel_pad_bottoming: 0.044765718317097525
          heel_pad_hysteresis: 0.0611145880434186
          torque_onset: 0.044765718317097525
          arm_mass: 0.044765718317097525
          cubic_coupling: 0.044765718317097525
          plate_dynamics: 0.044765718317097525
          pair: 0.052137859634607764
        floor: 0.044765718317097525
        order_statistic: 'the 20-th smallest of 20: exceeded by a new null with probability
          0.048'
  decision_uses: reduction_thresholds (per extension; reduction_threshold is the pooled
    one, kept for comparison), structure_threshold_percent
  regenerate: python -m benchmarks.diagnosis --subset calibration --recalibrate --out
    DIR && python -m benchmarks.diagnosis.calibrate DIR --write
  null_values:
  - name: cal-null-r01
    seed: 1000
    d_star: 0.03155255457496198
    best_single: 0.03155255457496198
    pair_excess: -0.10704026021974089
    structure: 0.5654886369935824
    kind: 'null'
  - name: cal-null-r02
    seed: 1001
    d_star: 0.05267242459165444
    best_single: 0.05267242459165444
    pair_excess: -0.08462634650129519
    structure: 0.3989959827035996
    kind: 'null'
  - name: cal-null-r03
    seed: 1002
    d_star: 0.06165663112559816
    best_single: 0.054718755825536536
    pair_excess: 0.06165663112559816
    structure: 0.31223966339151044
    kind: 'null'
  - name: cal-null-r04
    seed: 1003
    d_star: 0.05859654180110696
    best_single: 0.05859654180110696
    pair_excess: 0.013017445351400037
    structure: 0.45928760662278567
    kind: 'null'
  - name: cal-null-r05
    seed: 1004
    d_star: 0.06094899615341276
    best_single: 0.06094899615341276
    pair_excess: 0.05037515013317628
    structure: 0.525648331373552
    kind: 'null'
  - name: cal-null-r06
    seed: 1005
    d_star: 0.22229703921399357
    best_single: 0.22229703921399357
    pair_excess: 0.0
    structure: 0.3973619142643356
    kind: 'null'
  - name: cal-null-r07
    seed: 1006
    d_star: 0.18166829324313227
    best_single: 0.18166829324313227
    pair_excess: 0.10123607776126464
    structure: 0.5906157270263661
    kind: 'null'
  - name: cal-null-r08
    seed: 1007
    d_star: 0.012075023944357777
    best_single: 0.010854498674767288
    pair_excess: 0.012075023944357777
    structure: 0.4292526671403306
    kind: 'null'
  - name: cal-null-r09
    seed: 1008
    d_star: 0.2154208832382528
    best_single: 0.2154208832382528
    pair_excess: 0.0679389471035372
    structure: 1.355559641188961
    kind: 'null'
  - name: cal-null-r10
    seed: 1009
    d_star: 0.35120026531816806
    best_single: 0.35120026531816806
    pair_excess: -0.03271111710261443
    structure: 0.403541640370621
    kind: 'null'
  - name: cal-null-r11
    seed: 1010
    d_star: 0.23256919360954187
    best_single: 0.23256919360954187
    pair_excess: -0.004764065880940582
    structure: 1.2038198455551488
    kind: 'null'
  - name: cal-null-r12
    seed: 1011
    d_star: 0.4772691924659661
    best_single: 0.4772691924659661
    pair_excess: -0.003127598429103484
    structure: 0.3584211872496793
    kind: 'null'
  - name: cal-null-r13
    seed: 1012
    d_star: 0.24321118285544274
    best_single: 0.24321118285544274
    pair_excess: -0.0441913355311202
    structure: 0.5909082073300865
    kind: 'null'
  - name: cal-null-r14
    seed: 1013
    d_star: 0.24404642304053548
    best_single: 0.24404642304053548
    pair_excess: -0.010182305840959804
    structure: 0.30258213686641716
    kind: 'null'
  - name: cal-null-r15
    seed: 1014
    d_star: 0.4169181916930521
    best_single: 0.4169181916930521
    pair_excess: 0.023546563676258736
    structure: 0.7415171999235292
    kind: 'null'
  - name: cal-null-r16
    seed: 1015
    d_star: 0.07379117086216369
    best_single: 0.07379117086216369
    pair_excess: -0.008779902297736841
    structure: 0.39144082950046905
    kind: 'null'
  - name: cal-null-r17
    seed: 1016
    d_star: 0.07430928746190746
    best_single: 0.07430928746190746
    pair_excess: 0.0
    structure: 0.24836684542838167
    kind: 'null'
  - name: cal-null-r18
    seed: 1017
    d_star: 0.1077586932359037
    best_single: 0.1077586932359037
    pair_excess: 0.0548350087863384
    structure: 0.8701045726178309
    kind: 'null'
  - name: cal-null-r19
    seed: 1018
    d_star: 0.10206812735257975
    best_single: 0.10206812735257975
    pair_excess: 0.07973388096091572
    structure: 0.5887351614398
    kind: 'null'
  - name: cal-null-r20
    seed: 1019
    d_star: 0.034677465716219213
    best_single: 0.034677465716219213
    pair_excess: -0.058765943285162825
    structure: 0.2326707265346329
    kind: 'null'
  - name: cal-null-r21
    seed: 1020
    d_star: 0.3066150334245348
    best_single: 0.3066150334245348
    pair_excess: 0.05640643989723004
    structure: 0.928730225349158
    kind: 'null'
  - name: cal-null-r22
    seed: 1021
    d_star: 0.08692904892939357
    best_single: 0.08692904892939357
    pair_excess: -0.16086193300427476
    structure: 0.8742874875997065
    kind: 'null'
  - name: cal-null-r23
    seed: 1022
    d_star: 0.04416270117016996
    best_single: 0.04416270117016996
    pair_excess: 0.015617685925259694
    structure: 0.3403879139186297
    kind: 'null'
  - name: cal-null-r24
    seed: 1023
    d_star: 0.0
    best_single: -0.012551122736942144
    pair_excess: -0.030524076206383643
    structure: 0.5124155253890541
    kind: 'null'
  - name: cal-null-r25
    seed: 1024
    d_star: 0.03787494593050422
    best_single: 0.03787494593050422
    pair_excess: -0.1960298599679292
    structure: 0.27962790118579023
    kind: 'null'
  - name: cal-null-r26
    seed: 1025
    d_star: 0.17391637939796234
    best_single: 0.17391637939796234
    pair_excess: 0.024962060517089157
    structure: 0.6111482717315833
    kind: 'null'
  - name: cal-null-r27
    seed: 1026
    d_star: 0.1515551496258093
    best_single: 0.1515551496258093
    pair_excess: -0.16410869109747994
    structure: 0.3263087195245696
    kind: 'null'
  - name: cal-null-r28
    seed: 1027
    d_star: 0.40450708826560855
    best_single: 0.40450708826560855
    pair_excess: 0.18016677839629147
    structure: 0.5958746951821021
    kind: 'null'
  - name: cal-null-r29
    seed: 1028
    d_star: 0.581665658798284
    best_single: 0.581665658798284
    pair_excess: -0.08422479745160627
    structure: 0.5530682648145676
    kind: 'null'
  - name: cal-null-r30
    seed: 1029
    d_star: 0.552230587199054
    best_single: 0.552230587199054
    pair_excess: -0.002728845289709403
    structure: 0.4479314180835309
    kind: 'null'
  - name: cal-null-r31
    seed: 1030
    d_star: 0.025713867077515995
    best_single: 0.025713867077515995
    pair_excess: -0.012847750681704295
    structure: 0.418058532233141
    kind: 'null'
  - name: cal-null-r32
    seed: 1031
    d_star: 0.7027455640034386
    best_single: 0.7027455640034386
    pair_excess: -0.200335315873842
    structure: 1.029556856591773
    kind: 'null'
  - name: cal-null-r33
    seed: 1032
    d_star: 0.0034484119177317085
    best_single: 0.0034484119177317085
    pair_excess: -0.014575842863642774
    structure: 0.9615667146813671
    kind: 'null'
  - name: cal-null-r34
    seed: 1033
    d_star: 0.14970818488553705
    best_single: 0.14970818488553705
    pair_excess: 0.08426912104728046
    structure: 0.3882911861081913
    kind: 'null'
  - name: cal-null-r35
    seed: 1034
    d_star: 0.0774317362272775
    best_single: 0.0774317362272775
    pair_excess: -0.03820750188735478
    structure: 0.3677145640522489
    kind: 'null'
  - name: cal-null-r36
    seed: 1035
    d_star: 0.1733443376663918
    best_single: 0.1733443376663918
    pair_excess: -0.20978512309013253
    structure: 0.46862915853964543
    kind: 'null'
  - name: cal-null-r37
    seed: 1036
    d_star: 0.08738582130432482
    best_single: 0.014387076793543119
    pair_excess: 0.08738582130432482
    structure: 0.496576774151942
    kind: 'null'
  - name: cal-null-r38
    seed: 1037
    d_star: 0.7850849254426577
    best_single: 0.7850849254426577
    pair_excess: 0.0037580824971553684
    structure: 1.1795586322381553
    kind: 'null'
  - name: cal-null-r39
    seed: 1038
    d_star: 0.1669084621710204
    best_single: 0.1669084621710204
    pair_excess: 0.0035107785374842715
    structure: 0.27088190795455047
    kind: 'null'
  - name: cal-null-r40
    seed: 1039
    d_star: 0.03985396745138148
    best_single: 0.03985396745138148
    pair_excess: -0.0759531318844372
    structure: 0.6358269257682984
    kind: 'null'
  - name: cal-null-r41
    seed: 1040
    d_star: 0.4314654060129355
    best_single: 0.4314654060129355
    pair_excess: 0.05696954508759955
    structure: 0.5851042035219745
    kind: 'null'
  - name: cal-null-r42
    seed: 1041
    d_star: 0.10749791123659536
    best_single: 0.10749791123659536
    pair_excess: 0.04900704705451453
    structure: 0.2424338810799957
    kind: 'null'
  - name: cal-null-r43
    seed: 1042
    d_star: 0.5197323674627284
    best_single: 0.5197323674627284
    pair_excess: 0.006513146350748178
    structure: 0.7233056738121224
    kind: 'null'
  - name: cal-null-r44
    seed: 1043
    d_star: 0.03561177986836028
    best_single: 0.03561177986836028
    pair_excess: 0.0105923605413496
    structure: 0.46809581953187185
    kind: 'null'
  - name: cal-null-r45
    seed: 1044
    d_star: 0.18700829000042185
    best_single: 0.18700829000042185
    pair_excess: 0.03261974688010283
    structure: 0.9421268832322242
    kind: 'null'
  - name: cal-null-r46
    seed: 1045
    d_star: 0.13224411607046505
    best_single: 0.13224411607046505
    pair_excess: -0.0888807810823623
    structure: 0.48870936771157475
    kind: 'null'
  - name: cal-null-r47
    seed: 1046
    d_star: 0.0781098289733082
    best_single: 0.0781098289733082
    pair_excess: -0.02739570095055499
    structure: 0.5108935487170053
    kind: 'null'
  - name: cal-null-r48
    seed: 1047
    d_star: 0.23858493447462703
    best_single: 0.23858493447462703
    pair_excess: 0.0067018936411361585
    structure: 1.0381788185354663
    kind: 'null'
  - name: cal-null-r49
    seed: 1048
    d_star: 0.5765796346279469
    best_single: 0.5765796346279469
    pair_excess: -0.008118985098075071
    structure: 0.5734562224068515
    kind: 'null'
  - name: cal-null-r50
    seed: 1049
    d_star: 0.10531858871468591
    best_single: 0.10531858871468591
    pair_excess: 0.07363796350204466
    structure: 0.17295280373067737
    kind: 'null'
  - name: cal-null-r51
    seed: 1050
    d_star: 0.42408788068442504
    best_single: 0.42408788068442504
    pair_excess: 0.060825808889472976
    structure: 0.7672438644758727
    kind: 'null'
  - name: cal-null-r52
    seed: 1051
    d_star: 0.0
    best_single: -0.006879265552367286
    pair_excess: -0.029020012390394534
    structure: 0.2688148080653825
    kind: 'null'
  - name: cal-null-r53
    seed: 1052
    d_star: 0.04671239596800647
    best_single: -0.027865678039838304
    pair_excess: 0.04671239596800647
    structure: 0.2016783732455384
    kind: 'null'
  - name: cal-null-r54
    seed: 1053
    d_star: 0.0
    best_single: -0.004200023600717362
    pair_excess: -0.03534348974124679
    structure: 0.7524520178560661
    kind: 'null'
  - name: cal-null-r55
    seed: 1054
    d_star: 0.13563751729303541
    best_single: 0.13563751729303541
    pair_excess: 0.024715450438633768
    structure: 0.18922183601646947
    kind: 'null'
  - name: cal-null-r56
    seed: 1055
    d_star: 0.04852740974103076
    best_single: 0.04852740974103076
    pair_excess: 0.0008656214608410151
    structure: 0.25110983171186047
    kind: 'null'
  - name: cal-null-r57
    seed: 1056
    d_star: 0.012961208246845435
    best_single: 0.012961208246845435
    pair_excess: -0.03308132089790805
    structure: 0.4539436720255375
    kind: 'null'
  - name: cal-null-r58
    seed: 1057
    d_star: 0.06626000933125609
    best_single: 0.06626000933125609
    pair_excess: 0.03728891500080522
    structure: 0.4657003501575031
    kind: 'null'
  - name: cal-null-r59
    seed: 1058
    d_star: 0.10907457684461919
    best_single: 0.10907457684461919
    pair_excess: -0.18348622829467998
    structure: 0.483458275770114
    kind: 'null'
  - name: cal-gnull-r01
    seed: 9000
    d_star: 0.044848536477865686
    best_single: 0.044848536477865686
    pair_excess: -0.42121842978434865
    structure: 0.9120807850958181
    kind: generator_null
  - name: cal-gnull-r02
    seed: 9001
    d_star: 0.06636470053680121
    best_single: 0.06636470053680121
    pair_excess: 0.037813982108412914
    structure: 1.1529965508360536
    kind: generator_null
  - name: cal-gnull-r03
    seed: 9002
    d_star: 0.059364550545624395
    best_single: 0.059364550545624395
    pair_excess: 0.01998638729510982
    structure: 1.1328615784901874
    kind: generator_null
  - name: cal-gnull-r04
    seed: 9003
    d_star: 0.05610891349870062
    best_single: 0.05610891349870062
    pair_excess: 0.03953895767001281
    structure: 1.1346988441386348
    kind: generator_null
  - name: cal-gnull-r05
    seed: 9004
    d_star: 0.05707305295625331
    best_single: 0.05707305295625331
    pair_excess: 0.009104722398288523
    structure: 1.0402511803859544
    kind: generator_null
  - name: cal-gnull-r06
    seed: 9005
    d_star: 0.049454235571439686
    best_single: 0.015664412806805528
    pair_excess: 0.049454235571439686
    structure: 0.8094660088822008
    kind: generator_null
  - name: cal-gnull-r07
    seed: 9006
    d_star: 0.044682900156329364
    best_single: 0.044682900156329364
    pair_excess: -0.0060718285669706384
    structure: 1.0635241662345458
    kind: generator_null
  - name: cal-gnull-r08
    seed: 9007
    d_star: 0.06829017743750032
    best_single: 0.06829017743750032
    pair_excess: 2.7407680908031473e-05
    structure: 1.4746520206913905
    kind: generator_null
  - name: cal-gnull-r09
    seed: 9008
    d_star: 0.04383123691723356
    best_single: 0.04383123691723356
    pair_excess: 0.018195412111017717
    structure: 0.9247960412628717
    kind: generator_null
  - name: cal-gnull-r10
    seed: 9009
    d_star: 0.12115666568130212
    best_single: 0.12115666568130212
    pair_excess: 0.0698688689149366
    structure: 1.1248414090058916
    kind: generator_null
  - name: cal-gnull-r11
    seed: 9010
    d_star: 0.1413777300275385
    best_single: 0.1413777300275385
    pair_excess: 0.05101907483542356
    structure: 1.0495448173180613
    kind: generator_null
  - name: cal-gnull-r12
    seed: 9011
    d_star: 0.03800643820631633
    best_single: 0.028837488805735223
    pair_excess: 0.03800643820631633
    structure: 0.964527130772754
    kind: generator_null
  - name: cal-gnull-r13
    seed: 9012
    d_star: 0.09854425657296484
    best_single: 0.09854425657296484
    pair_excess: 0.015491311146000775
    structure: 1.1086520266158673
    kind: generator_null
  - name: cal-gnull-r14
    seed: 9013
    d_star: 0.13280472082248196
    best_single: 0.13280472082248196
    pair_excess: 0.05009078109185494
    structure: 1.404856176167565
    kind: generator_null
  - name: cal-gnull-r15
    seed: 9014
    d_star: 0.0497166908668254
    best_single: 0.041279504665550526
    pair_excess: 0.0497166908668254
    structure: 1.429199173559145
    kind: generator_null
  - name: cal-gnull-r16
    seed: 9015
    d_star: 0.06500837200706744
    best_single: 0.05593875735637954
    pair_excess: 0.06500837200706744
    structure: 1.0452526006851266
    kind: generator_null
  - name: cal-gnull-r17
    seed: 9016
    d_star: 0.09777503897176076
    best_single: 0.07646728540113623
    pair_excess: 0.09777503897176076
    structure: 1.0786048326645248
    kind: generator_null
  - name: cal-gnull-r18
    seed: 9017
    d_star: 0.10916441791108622
    best_single: 0.10916441791108622
    pair_excess: 0.021978243780352402
    structure: 1.0141392444294839
    kind: generator_null
  - name: cal-gnull-r19
    seed: 9018
    d_star: 0.08718926833549534
    best_single: 0.08718926833549534
    pair_excess: 0.05549421403216037
    structure: 1.1252208247526356
    kind: generator_null
  - name: cal-gnull-r20
    seed: 9019
    d_star: 0.06366210180226639
    best_single: 0.025967230052879597
    pair_excess: 0.06366210180226639
    structure: 1.0773120105151754
    kind: generator_null
landings:
  forefoot:
    reduction_threshold: 0.5370385566679609
    reduction_thresholds:
      viscera: 1.4024740343216606
      heel_pad_bottoming: 0.3426877630130759
      heel_pad_hysteresis: 0.3426877630130759
      torque_onset: 0.3426877630130759
      arm_mass: 0.3426877630130759
      cubic_coupling: 0.3426877630130759
      plate_dynamics: 0.5488337251660784
      stretch_reflex: 0.7204925238055897
      pair: 0.3426877630130759
    structure_threshold_percent: 2.8728557117969995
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
          reduction_threshold: 0.4777348284616191
          structure_threshold_percent: 1.1825651438389002
          reduction_thresholds:
            viscera: 0.4694577013009092
            heel_pad_bottoming: 0.3426877630130759
            heel_pad_hysteresis: 0.3426877630130759
            torque_onset: 0.3426877630130759
            arm_mass: 0.3426877630130759
            cubic_coupling: 0.3426877630130759
            plate_dynamics: 0.5488337251660784
            stretch_reflex: 0.3426877630130759
            pair: 0.3426877630130759
          per_extension:
            c: 5.274123746509972
            scale:
              viscera: 0.08901150671930325
              heel_pad_bottoming: 0.0649752981696422
              heel_pad_hysteresis: 0.0649752981696422
              torque_onset: 0.0649752981696422
              arm_mass: 0.0649752981696422
              cubic_coupling: 0.0649752981696422
              plate_dynamics: 0.10406159421823508
              stretch_reflex: 0.0649752981696422
              pair: 0.0649752981696422
            floor: 0.0649752981696422
            order_statistic: 'the 57-th smallest of 59: exceeded by a new null with
              probability 0.050'
        generator_null:
          what: generator-made (pipeline.synthetic's files through the workflow's
            adapters, generated.py)
          cases: 20
          seeds: 9000-9019
          order_statistic: 'the 20-th smallest of 20: a new null exceeds it with probability
            0.048 (distribution-free), per statistic'
          reduction_threshold: 0.5370385566679609
          structure_threshold_percent: 2.8728557117969995
          reduction_thresholds:
            viscera: 1.4024740343216606
            heel_pad_bottoming: 0.2407336168562451
            heel_pad_hysteresis: 0.2407336168562451
            torque_onset: 0.2407336168562451
            arm_mass: 0.2407336168562451
            cubic_coupling: 0.2407336168562451
            plate_dynamics: 0.2407336168562451
            stretch_reflex: 0.7204925238055897
            pair: 0.2407336168562451
          per_extension:
            c: 3.1129055382355877
            scale:
              viscera: 0.450535365463287
              heel_pad_bottoming: 0.07733405781169134
              heel_pad_hysteresis: 0.07733405781169134
              torque_onset: 0.07733405781169134
              arm_mass: 0.07733405781169134
              cubic_coupling: 0.07733405781169134
              plate_dynamics: 0.07733405781169134
              stretch_reflex: 0.23145338493437514
              pair: 0.07733405781169134
            floor: 0.07733405781169134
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
        d_star: 0.29777151126851886
        best_single: 0.29777151126851886
        pair_excess: 0.03167664021827399
        structure: 0.4505728360810398
        kind: 'null'
      - name: cal-ff-null-r02
        seed: 1001
        d_star: 0.027035938684323635
        best_single: 0.027035938684323635
        pair_excess: -0.0017926283193521186
        structure: 0.31404736820401524
        kind: 'null'
      - name: cal-ff-null-r03
        seed: 1002
        d_star: 0.15441499421468674
        best_single: 0.15441499421468674
        pair_excess: -0.25228831035945254
        structure: 0.6183378544392384
        kind: 'null'
      - name: cal-ff-null-r04
        seed: 1003
        d_star: 0.11366931326559282
        best_single: 0.11366931326559282
        pair_excess: 0.09806414875826708
        structure: 0.7333442280335829
        kind: 'null'
      - name: cal-ff-null-r05
        seed: 1004
        d_star: 0.10668110817188226
        best_single: 0.10668110817188226
        pair_excess: 0.00655639833981414
        structure: 0.6919664930156448
        kind: 'null'
      - name: cal-ff-null-r06
        seed: 1005
        d_star: 0.08334667474929136
        best_single: 0.08334667474929136
        pair_excess: 0.07937175371571614
        structure: 0.568281615817816
        kind: 'null'
      - name: cal-ff-null-r07
        seed: 1006
        d_star: 0.04852654540802137
        best_single: 0.0011391329763453806
        pair_excess: 0.04852654540802137
        structure: 0.6106181165896261
        kind: 'null'
      - name: cal-ff-null-r08
        seed: 1007
        d_star: 0.07935536433118351
        best_single: 0.07935536433118351
        pair_excess: 0.023023986971289934
        structure: 0.6475269986099601
        kind: 'null'
      - name: cal-ff-null-r09
        seed: 1008
        d_star: 0.5399606329564253
        best_single: 0.5399606329564253
        pair_excess: -0.014463121799123124
        structure: 1.5441987481613824
        kind: 'null'
      - name: cal-ff-null-r10
        seed: 1009
        d_star: 0.10501068998144436
        best_single: 0.10501068998144436
        pair_excess: 0.07926192098028395
        structure: 0.49975317700217536
        kind: 'null'
      - name: cal-ff-null-r11
        seed: 1010
        d_star: 0.04964527038313482
        best_single: 0.04964527038313482
        pair_excess: 0.01454448009842424
        structure: 0.42283541529963686
        kind: 'null'
      - name: cal-ff-null-r12
        seed: 1011
        d_star: 0.12423913959441168
        best_single: 0.12423913959441168
        pair_excess: -0.056382552857285106
        structure: 0.791229233108319
        kind: 'null'
      - name: cal-ff-null-r13
        seed: 1012
        d_star: 0.04747468671415245
        best_single: 0.04747468671415245
        pair_excess: -0.09241720837224321
        structure: 0.5251522032338605
        kind: 'null'
      - name: cal-ff-null-r14
        seed: 1013
        d_star: 0.023182139487337827
        best_single: 0.02004058832222766
        pair_excess: 0.023182139487337827
        structure: 0.5291643369846588
        kind: 'null'
      - name: cal-ff-null-r15
        seed: 1014
        d_star: 0.4174293378951155
        best_single: 0.4174293378951155
        pair_excess: 0.017115105605895464
        structure: 1.0597251442676447
        kind: 'null'
      - name: cal-ff-null-r16
        seed: 1015
        d_star: 0.2839846365061931
        best_single: 0.2839846365061931
        pair_excess: 0.13333736836475452
        structure: 0.7041320153601305
        kind: 'null'
      - name: cal-ff-null-r17
        seed: 1016
        d_star: 0.01887955585669543
        best_single: 0.01887955585669543
        pair_excess: 0.0
        structure: 0.5720716733306868
        kind: 'null'
      - name: cal-ff-null-r18
        seed: 1017
        d_star: 0.022991780388425753
        best_single: 0.022991780388425753
        pair_excess: -0.02607530950810555
        structure: 0.6030458474147586
        kind: 'null'
      - name: cal-ff-null-r19
        seed: 1018
        d_star: 0.17888241836885677
        best_single: 0.17888241836885677
        pair_excess: 0.10040698092512645
        structure: 0.3803013412851415
        kind: 'null'
      - name: cal-ff-null-r20
        seed: 1019
        d_star: 0.10227002174545285
        best_single: 0.10227002174545285
        pair_excess: 0.011201187685180414
        structure: 0.7454274017783767
        kind: 'null'
      - name: cal-ff-null-r21
        seed: 1020
        d_star: 0.003987805140386547
        best_single: 0.003987805140386547
        pair_excess: 0.0
        structure: 0.9135418386196295
        kind: 'null'
      - name: cal-ff-null-r22
        seed: 1021
        d_star: 0.4777348284616191
        best_single: 0.4777348284616191
        pair_excess: 0.05268343291314104
        structure: 0.9543287396214198
        kind: 'null'
      - name: cal-ff-null-r23
        seed: 1022
        d_star: 0.06056168045067223
        best_single: 0.06056168045067223
        pair_excess: -0.005578442588204946
        structure: 0.8616826017022916
        kind: 'null'
      - name: cal-ff-null-r24
        seed: 1023
        d_star: 0.15623776548476842
        best_single: 0.15623776548476842
        pair_excess: 0.036834056474353116
        structure: 0.4535189331735078
        kind: 'null'
      - name: cal-ff-null-r25
        seed: 1024
        d_star: 0.05036651483839649
        best_single: 0.05036651483839649
        pair_excess: -0.04634331193768326
        structure: 0.1632651797989768
        kind: 'null'
      - name: cal-ff-null-r26
        seed: 1025
        d_star: 0.19603327580372198
        best_single: 0.19603327580372198
        pair_excess: 0.0
        structure: 0.4435821304853958
        kind: 'null'
      - name: cal-ff-null-r27
        seed: 1026
        d_star: 0.14498681020127535
        best_single: 0.14498681020127535
        pair_excess: -0.026415290101419187
        structure: 0.30315339595219815
        kind: 'null'
      - name: cal-ff-null-r28
        seed: 1027
        d_star: 0.3426877630130759
        best_single: 0.3426877630130759
        pair_excess: 0.004465898012598113
        structure: 0.7787701183646254
        kind: 'null'
      - name: cal-ff-null-r29
        seed: 1028
        d_star: 0.07761565521027824
        best_single: 0.07761565521027824
        pair_excess: -0.3165954840454388
        structure: 0.31618766225797607
        kind: 'null'
      - name: cal-ff-null-r30
        seed: 1029
        d_star: 0.4208103615814176
        best_single: 0.4208103615814176
        pair_excess: -0.02614859456904861
        structure: 1.4092597941931602
        kind: 'null'
      - name: cal-ff-null-r31
        seed: 1030
        d_star: 0.01941366025924851
        best_single: 0.01941366025924851
        pair_excess: -0.001966461172867362
        structure: 0.3904557188022183
        kind: 'null'
      - name: cal-ff-null-r32
        seed: 1031
        d_star: 0.2650252695948967
        best_single: 0.2650252695948967
        pair_excess: 0.1422524821400657
        structure: 0.7381611289073752
        kind: 'null'
      - name: cal-ff-null-r33
        seed: 1032
        d_star: 0.09199728569198196
        best_single: 0.09199728569198196
        pair_excess: -0.010458980736734236
        structure: 0.8535898053868555
        kind: 'null'
      - name: cal-ff-null-r34
        seed: 1033
        d_star: 0.13544711558310063
        best_single: 0.13544711558310063
        pair_excess: -0.06497226976903647
        structure: 0.9331389896159223
        kind: 'null'
      - name: cal-ff-null-r35
        seed: 1034
        d_star: 0.11961602925194836
        best_single: 0.11961602925194836
        pair_excess: -0.042513504390710666
        structure: 0.7472706759268666
        kind: 'null'
      - name: cal-ff-null-r36
        seed: 1035
        d_star: 0.1635424646653293
        best_single: 0.1635424646653293
        pair_excess: 0.00908232803415443
        structure: 0.755826790872743
        kind: 'null'
      - name: cal-ff-null-r37
        seed: 1036
        d_star: 0.13246494239280637
        best_single: 0.13246494239280637
        pair_excess: -0.015709490065051845
        structure: 0.8092463252191322
        kind: 'null'
      - name: cal-ff-null-r38
        seed: 1037
        d_star: 0.030135310171632623
        best_single: 0.030135310171632623
        pair_excess: 0.000358235572286425
        structure: 0.5036514680147035
        kind: 'null'
      - name: cal-ff-null-r39
        seed: 1038
        d_star: 0.15941390334315542
        best_single: 0.15941390334315542
        pair_excess: 0.08768063186159458
        structure: 0.46242872201970986
        kind: 'null'
      - name: cal-ff-null-r40
        seed: 1039
        d_star: 0.13678758253709522
        best_single: 0.09473249513927107
        pair_excess: 0.13678758253709522
        structure: 0.3995401882314162
        kind: 'null'
      - name: cal-ff-null-r41
        seed: 1040
        d_star: 0.23439445272424297
        best_single: 0.23439445272424297
        pair_excess: -0.13081696656331343
        structure: 0.9165536219794104
        kind: 'null'
      - name: cal-ff-null-r42
        seed: 1041
        d_star: 0.4391280951239577
        best_single: 0.4391280951239577
        pair_excess: 0.09496020759002965
        structure: 0.6355643760575184
        kind: 'null'
      - name: cal-ff-null-r43
        seed: 1042
        d_star: 0.1481863991515764
        best_single: 0.1481863991515764
        pair_excess: 0.031216735061772694
        structure: 0.2883486608873746
        kind: 'null'
      - name: cal-ff-null-r44
        seed: 1043
        d_star: 0.19716439598283786
        best_single: 0.19716439598283786
        pair_excess: 0.0018010868450528683
        structure: 0.7640072796654144
        kind: 'null'
      - name: cal-ff-null-r45
        seed: 1044
        d_star: 0.5419001302881732
        best_single: 0.5419001302881732
        pair_excess: 0.0
        structure: 0.97114843508445
        kind: 'null'
      - name: cal-ff-null-r46
        seed: 1045
        d_star: 0.0
        best_single: -0.0060382742749880425
        pair_excess: -0.053274292092444275
        structure: 0.48946845957820906
        kind: 'null'
      - name: cal-ff-null-r47
        seed: 1046
        d_star: 0.27781011164060276
        best_single: 0.27781011164060276
        pair_excess: -0.15245232175754464
        structure: 0.5585546852731404
        kind: 'null'
      - name: cal-ff-null-r48
        seed: 1047
        d_star: 0.0
        best_single: -0.0029041225824757433
        pair_excess: 0.0
        structure: 0.5782959368272675
        kind: 'null'
      - name: cal-ff-null-r49
        seed: 1048
        d_star: 0.055443565009483886
        best_single: 0.055443565009483886
        pair_excess: -0.0030869543984811676
        structure: 0.6229752168064804
        kind: 'null'
      - name: cal-ff-null-r50
        seed: 1049
        d_star: 0.10946147890384883
        best_single: 0.10946147890384883
        pair_excess: -0.04254991649866535
        structure: 0.3814520179399339
        kind: 'null'
      - name: cal-ff-null-r51
        seed: 1050
        d_star: 0.1672897636664452
        best_single: 0.16504172789445948
        pair_excess: 0.1672897636664452
        structure: 1.1825651438389002
        kind: 'null'
      - name: cal-ff-null-r52
        seed: 1051
        d_star: 0.19626002358357908
        best_single: 0.19626002358357908
        pair_excess: 0.04274669812627396
        structure: 0.7877822335505131
        kind: 'null'
      - name: cal-ff-null-r53
        seed: 1052
        d_star: 0.18995259045396484
        best_single: 0.18995259045396484
        pair_excess: -0.10154226568925062
        structure: 0.5898805357191401
        kind: 'null'
      - name: cal-ff-null-r54
        seed: 1053
        d_star: 0.059389231848252066
        best_single: 0.059389231848252066
        pair_excess: 0.027757528576149104
        structure: 0.6216677780105822
        kind: 'null'
      - name: cal-ff-null-r55
        seed: 1054
        d_star: 0.09445387517087733
        best_single: 0.09445387517087733
        pair_excess: 0.0
        structure: 0.45006743757571016
        kind: 'null'
      - name: cal-ff-null-r56
        seed: 1055
        d_star: 0.11029463150156193
        best_single: 0.11029463150156193
        pair_excess: -0.0790819588850371
        structure: 0.4043880426504751
        kind: 'null'
      - name: cal-ff-null-r57
        seed: 1056
        d_star: 0.05215670230005376
        best_single: 0.05215670230005376
        pair_excess: -0.016892060629721373
        structure: 0.43062463065493906
        kind: 'null'
      - name: cal-ff-null-r58
        seed: 1057
        d_star: 0.23019405754878342
        best_single: 0.23019405754878342
        pair_excess: -0.07215897795095083
        structure: 0.4793576674250945
        kind: 'null'
      - name: cal-ff-null-r59
        seed: 1058
        d_star: 0.32174434667405294
        best_single: 0.32174434667405294
        pair_excess: -0.011472803291744382
        structure: 0.7628300465614528
        kind: 'null'
      - name: cal-ff-gnull-r01
        seed: 9000
        d_star: 0.4593498147606102
        best_single: 0.4593498147606102
        pair_excess: 0.009080491061323248
        structure: 2.366617601625737
        kind: generator_null
      - name: cal-ff-gnull-r02
        seed: 9001
        d_star: 0.25150923990628216
        best_single: 0.25150923990628216
        pair_excess: 0.1658534731172846
        structure: 2.3826394181173978
        kind: generator_null
      - name: cal-ff-gnull-r03
        seed: 9002
        d_star: 0.5047825138623078
        best_single: 0.5047825138623078
        pair_excess: -0.004604384527637451
        structure: 2.550619453685883
        kind: generator_null
      - name: cal-ff-gnull-r04
        seed: 9003
        d_star: 0.2399180070676069
        best_single: 0.2399180070676069
        pair_excess: 0.18161892190149298
        structure: 2.2661059479153227
        kind: generator_null
      - name: cal-ff-gnull-r05
        seed: 9004
        d_star: 0.24542697673378022
        best_single: 0.24542697673378022
        pair_excess: 0.02439002103310217
        structure: 2.191399482028623
        kind: generator_null
      - name: cal-ff-gnull-r06
        seed: 9005
        d_star: 0.44759721569751254
        best_single: 0.44759721569751254
        pair_excess: 0.03130191189840337
        structure: 2.4882362097197572
        kind: generator_null
      - name: cal-ff-gnull-r07
        seed: 9006
        d_star: 0.5370385566679609
        best_single: 0.5370385566679609
        pair_excess: 0.007865703110921607
        structure: 2.644910464680124
        kind: generator_null
      - name: cal-ff-gnull-r08
        seed: 9007
        d_star: 0.15719822219101587
        best_single: 0.15719822219101587
        pair_excess: 0.14499211134318313
        structure: 2.7752525379679964
        kind: generator_null
      - name: cal-ff-gnull-r09
        seed: 9008
        d_star: 0.12620963648993244
        best_single: 0.08527447097546126
        pair_excess: 0.12620963648993244
        structure: 2.045679063678617
        kind: generator_null
      - name: cal-ff-gnull-r10
        seed: 9009
        d_star: 0.016266507363940308
        best_single: 0.016266507363940308
        pair_excess: -0.024268879233290797
        structure: 2.0200798045329966
        kind: generator_null
      - name: cal-ff-gnull-r11
        seed: 9010
        d_star: 0.21322205329238486
        best_single: 0.21322205329238486
        pair_excess: -0.002547290785911316
        structure: 1.8174793820027602
        kind: generator_null
      - name: cal-ff-gnull-r12
        seed: 9011
        d_star: 0.2957129541545286
        best_single: 0.2957129541545286
        pair_excess: -0.022270721840455976
        structure: 2.2004325116536743
        kind: generator_null
      - name: cal-ff-gnull-r13
        seed: 9012
        d_star: 0.2668468112162259
        best_single: 0.2668468112162259
        pair_excess: 0.04413386128239094
        structure: 2.2665681869190175
        kind: generator_null
      - name: cal-ff-gnull-r14
        seed: 9013
        d_star: 0.11567550332477294
        best_single: 0.11567550332477294
        pair_excess: 0.015296191930309955
        structure: 2.4650968012396755
        kind: generator_null
      - name: cal-ff-gnull-r15
        seed: 9014
        d_star: 0.30848518054599616
        best_single: 0.30848518054599616
        pair_excess: 0.017184152287907595
        structure: 2.3301033113745673
        kind: generator_null
      - name: cal-ff-gnull-r16
        seed: 9015
        d_star: 0.4158170733741654
        best_single: 0.4158170733741654
        pair_excess: -0.00301339840983883
        structure: 2.2927863744745896
        kind: generator_null
      - name: cal-ff-gnull-r17
        seed: 9016
        d_star: 0.2616866572609833
        best_single: 0.2616866572609833
        pair_excess: 0.015376156600821478
        structure: 2.5313164447397574
        kind: generator_null
      - name: cal-ff-gnull-r18
        seed: 9017
        d_star: 0.20544376172296908
        best_single: 0.20544376172296908
        pair_excess: 0.0458781909386492
        structure: 2.092191328358065
        kind: generator_null
      - name: cal-ff-gnull-r19
        seed: 9018
        d_star: 0.5066892305634993
        best_single: 0.5066892305634993
        pair_excess: 0.021791087545527277
        structure: 2.8728557117969995
        kind: generator_null
      - name: cal-ff-gnull-r20
        seed: 9019
        d_star: 0.5123421018953846
        best_single: 0.5123421018953846
        pair_excess: -0.21007754054000194
        structure: 2.8587646380590197
        kind: generator_null
