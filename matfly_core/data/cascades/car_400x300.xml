<?xml version="1.0"?>
<opencv_storage>
<cascade>
  <stageType>BOOST</stageType>
  <featureType>HAAR</featureType>
  <height>32</height>
  <width>48</width>
  <stageParams>
    <boostType>GAB</boostType>
    <minHitRate>0.995000005</minHitRate>
    <maxFalseAlarm>0.100000001</maxFalseAlarm>
    <weightTrimRate>0.949999988</weightTrimRate>
    <maxDepth>1</maxDepth>
    <maxWeakCount>100</maxWeakCount>
  </stageParams>
  <featureParams>
    <maxCatCount>0</maxCatCount>
    <featSize>1</featSize>
    <mode>BASIC</mode>
  </featureParams>
  <stageNum>5</stageNum>
  <stages>
    <!-- stage 0 -->
    <_>
      <maxWeakCount>6</maxWeakCount>
      <stageThreshold>-1.12489164</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 0 -0.0847159177</internalNodes>
          <leafValues>0.49950543 -0.895790219</leafValues></_>
        <_>
          <internalNodes>0 -1 1 0.0168953799</internalNodes>
          <leafValues>-0.934613168 0.408948362</leafValues></_>
        <_>
          <internalNodes>0 -1 2 -0.00316944532</internalNodes>
          <leafValues>0.3852126 -0.908787608</leafValues></_>
        <_>
          <internalNodes>0 -1 3 -0.0620150492</internalNodes>
          <leafValues>0.281735003 -0.853340685</leafValues></_>
        <_>
          <internalNodes>0 -1 4 -0.000489357219</internalNodes>
          <leafValues>0.510610819 -0.603273273</leafValues></_>
        <_>
          <internalNodes>0 -1 5 0.000325053465</internalNodes>
          <leafValues>-0.481038898 0.592276096</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>12</maxWeakCount>
      <stageThreshold>-0.945194304</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 6 0.00353420852</internalNodes>
          <leafValues>-0.887125194 -0.0507025048</leafValues></_>
        <_>
          <internalNodes>0 -1 7 -0.0147822956</internalNodes>
          <leafValues>0.187905207 -0.759063244</leafValues></_>
        <_>
          <internalNodes>0 -1 8 1.0315629e-05</internalNodes>
          <leafValues>-0.451941937 0.539931178</leafValues></_>
        <_>
          <internalNodes>0 -1 9 -0.00126549718</internalNodes>
          <leafValues>0.286092639 -0.781396806</leafValues></_>
        <_>
          <internalNodes>0 -1 10 -0.041647993</internalNodes>
          <leafValues>0.395792842 -0.644193232</leafValues></_>
        <_>
          <internalNodes>0 -1 4 -0.000322086649</internalNodes>
          <leafValues>0.448062867 -0.602621496</leafValues></_>
        <_>
          <internalNodes>0 -1 11 -4.10454304e-05</internalNodes>
          <leafValues>0.650703013 -0.318988174</leafValues></_>
        <_>
          <internalNodes>0 -1 12 -0.00014094144</internalNodes>
          <leafValues>0.670341969 -0.284760475</leafValues></_>
        <_>
          <internalNodes>0 -1 12 6.11225332e-05</internalNodes>
          <leafValues>-0.339351356 0.665615559</leafValues></_>
        <_>
          <internalNodes>0 -1 13 -0.0701885521</internalNodes>
          <leafValues>0.319102734 -0.673827052</leafValues></_>
        <_>
          <internalNodes>0 -1 14 2.25270323e-05</internalNodes>
          <leafValues>-0.725204647 0.317276567</leafValues></_>
        <_>
          <internalNodes>0 -1 15 -0.0299199857</internalNodes>
          <leafValues>0.570119023 -0.340475798</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>14</maxWeakCount>
      <stageThreshold>-1.24783647</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 16 -0.305302978</internalNodes>
          <leafValues>0.411111116 -0.690568268</leafValues></_>
        <_>
          <internalNodes>0 -1 17 0.00206680153</internalNodes>
          <leafValues>-0.674440444 0.317187876</leafValues></_>
        <_>
          <internalNodes>0 -1 18 0.192184299</internalNodes>
          <leafValues>0.158903062 -0.939403474</leafValues></_>
        <_>
          <internalNodes>0 -1 19 0.00498885941</internalNodes>
          <leafValues>-0.830469191 0.175883025</leafValues></_>
        <_>
          <internalNodes>0 -1 20 0.000132029731</internalNodes>
          <leafValues>-0.360369354 0.486825079</leafValues></_>
        <_>
          <internalNodes>0 -1 21 -0.00745188817</internalNodes>
          <leafValues>0.636386752 -0.255568773</leafValues></_>
        <_>
          <internalNodes>0 -1 22 -0.00907133706</internalNodes>
          <leafValues>0.24596867 -0.776799977</leafValues></_>
        <_>
          <internalNodes>0 -1 23 3.82380058e-05</internalNodes>
          <leafValues>-0.592139959 0.305348516</leafValues></_>
        <_>
          <internalNodes>0 -1 24 -5.58557713e-06</internalNodes>
          <leafValues>0.426122069 -0.451102257</leafValues></_>
        <_>
          <internalNodes>0 -1 25 -0.000937018252</internalNodes>
          <leafValues>0.19551219 -0.836875856</leafValues></_>
        <_>
          <internalNodes>0 -1 26 0.000826489762</internalNodes>
          <leafValues>-0.419376045 0.439201862</leafValues></_>
        <_>
          <internalNodes>0 -1 27 0.0233318508</internalNodes>
          <leafValues>-0.725744009 0.207205057</leafValues></_>
        <_>
          <internalNodes>0 -1 28 7.93409999e-05</internalNodes>
          <leafValues>-0.327300191 0.534222603</leafValues></_>
        <_>
          <internalNodes>0 -1 29 -0.00701169576</internalNodes>
          <leafValues>0.732099652 -0.220432103</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>20</maxWeakCount>
      <stageThreshold>-1.14886057</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 30 -6.71576854e-05</internalNodes>
          <leafValues>-0.122758619 -0.786677539</leafValues></_>
        <_>
          <internalNodes>0 -1 31 -4.78576112e-06</internalNodes>
          <leafValues>0.571025431 -0.361867726</leafValues></_>
        <_>
          <internalNodes>0 -1 32 -0.0256585702</internalNodes>
          <leafValues>-0.921526968 0.188862905</leafValues></_>
        <_>
          <internalNodes>0 -1 33 -0.0307986774</internalNodes>
          <leafValues>-0.801222086 0.243342102</leafValues></_>
        <_>
          <internalNodes>0 -1 34 0.000340069702</internalNodes>
          <leafValues>-0.66218245 0.192175135</leafValues></_>
        <_>
          <internalNodes>0 -1 35 -0.00161847123</internalNodes>
          <leafValues>-0.814445436 0.118509397</leafValues></_>
        <_>
          <internalNodes>0 -1 36 1.77124602e-05</internalNodes>
          <leafValues>-0.282577068 0.485987455</leafValues></_>
        <_>
          <internalNodes>0 -1 37 0.0033207112</internalNodes>
          <leafValues>0.163554654 -0.849773407</leafValues></_>
        <_>
          <internalNodes>0 -1 38 -0.00345495483</internalNodes>
          <leafValues>0.182810292 -0.625327766</leafValues></_>
        <_>
          <internalNodes>0 -1 39 0.114135042</internalNodes>
          <leafValues>0.109638058 -0.949097276</leafValues></_>
        <_>
          <internalNodes>0 -1 40 -0.051149793</internalNodes>
          <leafValues>-0.993061781 0.0790903121</leafValues></_>
        <_>
          <internalNodes>0 -1 41 -6.25105167e-05</internalNodes>
          <leafValues>0.363378733 -0.345068365</leafValues></_>
        <_>
          <internalNodes>0 -1 42 0.0016574543</internalNodes>
          <leafValues>0.144052342 -0.815424085</leafValues></_>
        <_>
          <internalNodes>0 -1 43 -0.00304443389</internalNodes>
          <leafValues>0.55396235 -0.241026178</leafValues></_>
        <_>
          <internalNodes>0 -1 44 -0.000475432025</internalNodes>
          <leafValues>0.436975211 -0.315328449</leafValues></_>
        <_>
          <internalNodes>0 -1 45 -0.014155793</internalNodes>
          <leafValues>0.601543903 -0.210805729</leafValues></_>
        <_>
          <internalNodes>0 -1 46 -0.00358325196</internalNodes>
          <leafValues>0.599386215 -0.162359655</leafValues></_>
        <_>
          <internalNodes>0 -1 47 0.00100504234</internalNodes>
          <leafValues>0.223870352 -0.53555423</leafValues></_>
        <_>
          <internalNodes>0 -1 48 -0.363019884</internalNodes>
          <leafValues>-0.886328936 0.130775288</leafValues></_>
        <_>
          <internalNodes>0 -1 49 -0.0451940298</internalNodes>
          <leafValues>0.17796424 -0.664849639</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>30</maxWeakCount>
      <stageThreshold>-1.26046777</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 50 -0.000100433695</internalNodes>
          <leafValues>-0.217550278 -0.777087033</leafValues></_>
        <_>
          <internalNodes>0 -1 51 4.07259504e-05</internalNodes>
          <leafValues>-0.429793 0.244966269</leafValues></_>
        <_>
          <internalNodes>0 -1 52 -1.88248378e-05</internalNodes>
          <leafValues>0.14428477 -0.671612442</leafValues></_>
        <_>
          <internalNodes>0 -1 53 -0.000632741721</internalNodes>
          <leafValues>0.425180256 -0.217766911</leafValues></_>
        <_>
          <internalNodes>0 -1 54 -0.000120826619</internalNodes>
          <leafValues>0.31766358 -0.301794291</leafValues></_>
        <_>
          <internalNodes>0 -1 55 -0.00857025571</internalNodes>
          <leafValues>-0.621948838 0.163766593</leafValues></_>
        <_>
          <internalNodes>0 -1 56 0.000262575748</internalNodes>
          <leafValues>-0.266646028 0.384648889</leafValues></_>
        <_>
          <internalNodes>0 -1 57 0.000827049604</internalNodes>
          <leafValues>0.119857565 -0.901745975</leafValues></_>
        <_>
          <internalNodes>0 -1 58 0.000992966117</internalNodes>
          <leafValues>-0.268566489 0.389230549</leafValues></_>
        <_>
          <internalNodes>0 -1 59 0.0419906937</internalNodes>
          <leafValues>0.0991829932 -0.964892328</leafValues></_>
        <_>
          <internalNodes>0 -1 60 -0.000154219306</internalNodes>
          <leafValues>0.393144548 -0.246889412</leafValues></_>
        <_>
          <internalNodes>0 -1 61 0.00106545002</internalNodes>
          <leafValues>0.117513187 -0.912112832</leafValues></_>
        <_>
          <internalNodes>0 -1 62 0.000133786467</internalNodes>
          <leafValues>-0.269358665 0.32458806</leafValues></_>
        <_>
          <internalNodes>0 -1 63 -0.00502071157</internalNodes>
          <leafValues>0.738074481 -0.12452694</leafValues></_>
        <_>
          <internalNodes>0 -1 64 -0.00364518818</internalNodes>
          <leafValues>0.51651293 -0.162021264</leafValues></_>
        <_>
          <internalNodes>0 -1 65 0.00429950608</internalNodes>
          <leafValues>0.123766363 -0.803185403</leafValues></_>
        <_>
          <internalNodes>0 -1 66 -7.00439341e-05</internalNodes>
          <leafValues>0.231065184 -0.374707162</leafValues></_>
        <_>
          <internalNodes>0 -1 67 -0.0208843462</internalNodes>
          <leafValues>-0.661435127 0.130458832</leafValues></_>
        <_>
          <internalNodes>0 -1 68 0.0017200904</internalNodes>
          <leafValues>-0.459733069 0.191580415</leafValues></_>
        <_>
          <internalNodes>0 -1 69 -0.000291206874</internalNodes>
          <leafValues>0.108953692 -0.725341678</leafValues></_>
        <_>
          <internalNodes>0 -1 70 0.00234625069</internalNodes>
          <leafValues>-0.304105163 0.286168128</leafValues></_>
        <_>
          <internalNodes>0 -1 71 -0.00225181039</internalNodes>
          <leafValues>0.729423642 -0.122752279</leafValues></_>
        <_>
          <internalNodes>0 -1 72 -0.00317480578</internalNodes>
          <leafValues>0.773995757 -0.0922624618</leafValues></_>
        <_>
          <internalNodes>0 -1 30 -4.15804861e-05</internalNodes>
          <leafValues>0.324292302 -0.282686025</leafValues></_>
        <_>
          <internalNodes>0 -1 73 -0.00109995715</internalNodes>
          <leafValues>-0.879924417 0.100143231</leafValues></_>
        <_>
          <internalNodes>0 -1 74 -1.84430028e-05</internalNodes>
          <leafValues>0.421205223 -0.245218083</leafValues></_>
        <_>
          <internalNodes>0 -1 75 8.6942222e-05</internalNodes>
          <leafValues>-0.262797713 0.404540569</leafValues></_>
        <_>
          <internalNodes>0 -1 76 0.0244544353</internalNodes>
          <leafValues>-0.0858554393 0.933988273</leafValues></_>
        <_>
          <internalNodes>0 -1 77 -5.45905004e-06</internalNodes>
          <leafValues>0.615638077 -0.125595868</leafValues></_>
        <_>
          <internalNodes>0 -1 78 -0.0293513089</internalNodes>
          <leafValues>0.56616801 -0.142830566</leafValues></_>
      </weakClassifiers></_>
  </stages>
  <features>
    <_>
      <rects>
        <_>20 1 11 21 -1.</_>
        <_>20 8 11 7 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>28 4 18 12 -1.</_>
        <_>37 4 9 12 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 9 14 4 -1.</_>
        <_>11 9 7 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 45 12 -1.</_>
        <_>2 6 45 6 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 21 10 8 -1.</_>
        <_>5 21 5 8 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>38 22 8 6 -1.</_>
        <_>42 22 4 6 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 12 16 9 -1.</_>
        <_>17 15 16 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 6 16 10 -1.</_>
        <_>8 6 8 10 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>46 19 2 7 -1.</_>
        <_>47 19 1 7 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 11 30 2 -1.</_>
        <_>26 11 10 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 4 16 15 -1.</_>
        <_>10 9 16 5 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 16 4 2 -1.</_>
        <_>2 16 2 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 21 4 4 -1.</_>
        <_>16 23 4 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 2 45 30 -1.</_>
        <_>18 2 15 30 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 9 2 10 -1.</_>
        <_>24 14 2 5 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 3 21 8 -1.</_>
        <_>31 3 7 8 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 1 24 30 -1.</_>
        <_>16 11 24 10 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 11 6 6 -1.</_>
        <_>14 14 6 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 5 29 26 -1.</_>
        <_>9 18 29 13 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>27 9 20 2 -1.</_>
        <_>37 9 10 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>30 23 11 2 -1.</_>
        <_>30 24 11 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 22 30 6 -1.</_>
        <_>14 24 30 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 7 16 8 -1.</_>
        <_>11 7 8 8 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>33 8 2 12 -1.</_>
        <_>33 14 2 6 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 20 4 5 -1.</_>
        <_>2 20 2 5 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>29 0 1 12 -1.</_>
        <_>29 6 1 6 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>44 12 4 12 -1.</_>
        <_>46 12 2 12 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 6 28 7 -1.</_>
        <_>33 6 14 7 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 20 8 3 -1.</_>
        <_>11 20 4 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 24 20 6 -1.</_>
        <_>10 26 20 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 17 24 2 -1.</_>
        <_>14 18 24 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>37 21 4 1 -1.</_>
        <_>39 21 2 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 3 20 16 -1.</_>
        <_>16 3 10 8 2.</_>
        <_>26 11 10 8 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 2 22 9 -1.</_>
        <_>25 2 11 9 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 10 1 10 -1.</_>
        <_>24 15 1 5 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 5 6 9 -1.</_>
        <_>24 5 2 9 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>33 19 3 4 -1.</_>
        <_>34 19 1 4 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 12 18 4 -1.</_>
        <_>23 12 6 4 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 9 27 8 -1.</_>
        <_>12 9 9 8 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 14 36 13 -1.</_>
        <_>27 14 18 13 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 6 22 26 -1.</_>
        <_>14 19 22 13 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 18 22 2 -1.</_>
        <_>12 19 22 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>27 11 9 6 -1.</_>
        <_>30 11 3 6 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 24 34 3 -1.</_>
        <_>10 25 34 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 12 4 4 -1.</_>
        <_>3 14 4 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 19 41 6 -1.</_>
        <_>0 21 41 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 23 43 3 -1.</_>
        <_>2 24 43 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 13 21 5 -1.</_>
        <_>19 13 7 5 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 3 45 27 -1.</_>
        <_>17 3 15 27 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 3 39 11 -1.</_>
        <_>20 3 13 11 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 10 19 2 -1.</_>
        <_>14 11 19 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>29 22 6 4 -1.</_>
        <_>29 24 6 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 7 34 2 -1.</_>
        <_>12 8 34 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>37 19 9 3 -1.</_>
        <_>40 19 3 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 20 8 3 -1.</_>
        <_>6 20 4 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 5 10 26 -1.</_>
        <_>17 18 10 13 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 19 9 4 -1.</_>
        <_>9 19 3 4 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 6 3 11 -1.</_>
        <_>18 6 1 11 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>27 15 18 6 -1.</_>
        <_>27 15 9 3 2.</_>
        <_>36 18 9 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 11 10 14 -1.</_>
        <_>9 18 10 7 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>27 23 8 3 -1.</_>
        <_>31 23 4 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 2 3 16 -1.</_>
        <_>25 2 1 16 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>46 6 2 13 -1.</_>
        <_>47 6 1 13 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 27 18 3 -1.</_>
        <_>18 28 18 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 23 8 6 -1.</_>
        <_>26 25 8 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 11 9 8 -1.</_>
        <_>14 11 3 8 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 11 4 4 -1.</_>
        <_>4 13 4 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>27 6 11 26 -1.</_>
        <_>27 19 11 13 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>30 11 10 5 -1.</_>
        <_>35 11 5 5 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 1 20 8 -1.</_>
        <_>2 5 20 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>38 12 8 11 -1.</_>
        <_>42 12 4 11 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 26 9 3 -1.</_>
        <_>23 27 9 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 28 11 3 -1.</_>
        <_>20 29 11 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 1 3 15 -1.</_>
        <_>23 1 1 15 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 13 8 4 -1.</_>
        <_>10 15 8 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 12 2 6 -1.</_>
        <_>9 12 1 3 2.</_>
        <_>10 15 1 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 24 16 6 -1.</_>
        <_>16 26 16 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 21 2 2 -1.</_>
        <_>16 21 1 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>45 3 2 24 -1.</_>
        <_>45 15 2 12 2.</_>
      </rects>
      <tilted>0</tilted></_>
  </features>
</cascade>
</opencv_storage>
