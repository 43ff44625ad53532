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
