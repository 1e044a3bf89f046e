<?xml version="1.0"?>
<opencv_storage>
<cascade>
  <stageType>BOOST</stageType>
  <featureType>HAAR</featureType>
  <height>24</height>
  <width>28</width>
  <stageParams>
    <boostType>GAB</boostType>
    <minHitRate>0.995</minHitRate>
    <maxFalseAlarm>0.1</maxFalseAlarm>
    <weightTrimRate>0.95</weightTrimRate>
    <maxDepth>1</maxDepth>
    <maxWeakCount>200</maxWeakCount>
  </stageParams>
  <featureParams>
    <maxCatCount>0</maxCatCount>
    <featSize>1</featSize>
    <mode>BASIC</mode>
  </featureParams>
  <stageNum>6</stageNum>
  <stages>
    <!-- stage 0 -->
    <_>
      <maxWeakCount>6</maxWeakCount>
      <stageThreshold>-1.37598348</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 0 0.00514276046</internalNodes>
          <leafValues>-0.948333323 0.539682567</leafValues></_>
        <_>
          <internalNodes>0 -1 1 -0.00111448648</internalNodes>
          <leafValues>0.588641524 -0.876888514</leafValues></_>
        <_>
          <internalNodes>0 -1 2 -0.180104047</internalNodes>
          <leafValues>0.508621037 -0.771172822</leafValues></_>
        <_>
          <internalNodes>0 -1 3 -0.044035852</internalNodes>
          <leafValues>0.281787068 -0.772158384</leafValues></_>
        <_>
          <internalNodes>0 -1 4 -0.0211730357</internalNodes>
          <leafValues>0.55454272 -0.451802433</leafValues></_>
        <_>
          <internalNodes>0 -1 5 0.00107321795</internalNodes>
          <leafValues>-0.323437721 0.696978092</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>16</maxWeakCount>
      <stageThreshold>-1.43076074</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 6 -0.194357455</internalNodes>
          <leafValues>0.278082877 -0.756633639</leafValues></_>
        <_>
          <internalNodes>0 -1 7 -0.000537826738</internalNodes>
          <leafValues>0.220146522 -0.84289217</leafValues></_>
        <_>
          <internalNodes>0 -1 8 -5.27767043e-05</internalNodes>
          <leafValues>0.420367867 -0.525087416</leafValues></_>
        <_>
          <internalNodes>0 -1 9 0.0027862275</internalNodes>
          <leafValues>-0.656027257 0.325640947</leafValues></_>
        <_>
          <internalNodes>0 -1 10 -0.000258058164</internalNodes>
          <leafValues>0.634890437 -0.346502274</leafValues></_>
        <_>
          <internalNodes>0 -1 11 -0.00120847067</internalNodes>
          <leafValues>0.535744905 -0.331398696</leafValues></_>
        <_>
          <internalNodes>0 -1 12 -8.66305636e-05</internalNodes>
          <leafValues>0.656693637 -0.260862201</leafValues></_>
        <_>
          <internalNodes>0 -1 13 -9.13226686e-05</internalNodes>
          <leafValues>0.677008808 -0.25013271</leafValues></_>
        <_>
          <internalNodes>0 -1 14 0.00023117708</internalNodes>
          <leafValues>-0.260266453 0.665822566</leafValues></_>
        <_>
          <internalNodes>0 -1 15 -0.000346478308</internalNodes>
          <leafValues>0.343498528 -0.466797411</leafValues></_>
        <_>
          <internalNodes>0 -1 16 -0.000201395247</internalNodes>
          <leafValues>0.353012204 -0.51924932</leafValues></_>
        <_>
          <internalNodes>0 -1 17 1.24669996e-05</internalNodes>
          <leafValues>-0.280730814 0.529188693</leafValues></_>
        <_>
          <internalNodes>0 -1 18 -3.73068178e-05</internalNodes>
          <leafValues>0.572733343 -0.29333055</leafValues></_>
        <_>
          <internalNodes>0 -1 19 -0.00228062784</internalNodes>
          <leafValues>0.28411594 -0.606335819</leafValues></_>
        <_>
          <internalNodes>0 -1 20 0.000133334834</internalNodes>
          <leafValues>-0.292905241 0.567129672</leafValues></_>
        <_>
          <internalNodes>0 -1 21 0.000513975509</internalNodes>
          <leafValues>-0.385696948 0.426220149</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>19</maxWeakCount>
      <stageThreshold>-0.729337633</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 22 1.10512574e-05</internalNodes>
          <leafValues>-0.60350877 0.409948528</leafValues></_>
        <_>
          <internalNodes>0 -1 23 -0.035739176</internalNodes>
          <leafValues>0.19866772 -0.777837873</leafValues></_>
        <_>
          <internalNodes>0 -1 22 -7.38787639e-05</internalNodes>
          <leafValues>0.707832217 -0.249903634</leafValues></_>
        <_>
          <internalNodes>0 -1 24 -4.07276966e-05</internalNodes>
          <leafValues>0.663977683 -0.214143351</leafValues></_>
        <_>
          <internalNodes>0 -1 25 -0.0030204053</internalNodes>
          <leafValues>-0.926615059 0.190068007</leafValues></_>
        <_>
          <internalNodes>0 -1 26 -0.0888907611</internalNodes>
          <leafValues>0.244331419 -0.573704004</leafValues></_>
        <_>
          <internalNodes>0 -1 27 -0.375977993</internalNodes>
          <leafValues>-0.958089054 0.178757548</leafValues></_>
        <_>
          <internalNodes>0 -1 28 3.68468682e-05</internalNodes>
          <leafValues>-0.287609816 0.601298392</leafValues></_>
        <_>
          <internalNodes>0 -1 29 0.000254685234</internalNodes>
          <leafValues>-0.466656387 0.358697861</leafValues></_>
        <_>
          <internalNodes>0 -1 30 -0.00121337618</internalNodes>
          <leafValues>0.230918676 -0.690275967</leafValues></_>
        <_>
          <internalNodes>0 -1 24 8.16995162e-05</internalNodes>
          <leafValues>-0.233339459 0.709455252</leafValues></_>
        <_>
          <internalNodes>0 -1 31 -0.0107153803</internalNodes>
          <leafValues>0.472862005 -0.282955885</leafValues></_>
        <_>
          <internalNodes>0 -1 32 -0.138164073</internalNodes>
          <leafValues>-0.928079188 0.157757416</leafValues></_>
        <_>
          <internalNodes>0 -1 33 -0.000485725759</internalNodes>
          <leafValues>0.622484982 -0.254758894</leafValues></_>
        <_>
          <internalNodes>0 -1 34 -0.000447218248</internalNodes>
          <leafValues>0.165797368 -0.930475652</leafValues></_>
        <_>
          <internalNodes>0 -1 35 3.02138687e-05</internalNodes>
          <leafValues>-0.360116035 0.348696262</leafValues></_>
        <_>
          <internalNodes>0 -1 36 6.28522175e-05</internalNodes>
          <leafValues>-0.301680088 0.443713546</leafValues></_>
        <_>
          <internalNodes>0 -1 37 -0.0253823921</internalNodes>
          <leafValues>-0.995218456 0.131978199</leafValues></_>
        <_>
          <internalNodes>0 -1 38 1.27244211e-05</internalNodes>
          <leafValues>-0.321038544 0.456870198</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>25</maxWeakCount>
      <stageThreshold>-0.993683457</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 39 1.27244211e-05</internalNodes>
          <leafValues>-0.615520298 0.0920526013</leafValues></_>
        <_>
          <internalNodes>0 -1 40 1.36867238e-05</internalNodes>
          <leafValues>-0.596706271 0.238899872</leafValues></_>
        <_>
          <internalNodes>0 -1 32 0.136508197</internalNodes>
          <leafValues>0.102530204 -0.92536509</leafValues></_>
        <_>
          <internalNodes>0 -1 41 -5.3503958e-05</internalNodes>
          <leafValues>0.561693609 -0.210467771</leafValues></_>
        <_>
          <internalNodes>0 -1 42 -0.00502392091</internalNodes>
          <leafValues>0.375759006 -0.292872608</leafValues></_>
        <_>
          <internalNodes>0 -1 43 3.70364469e-05</internalNodes>
          <leafValues>-0.195298776 0.601216257</leafValues></_>
        <_>
          <internalNodes>0 -1 43 -1.17849486e-05</internalNodes>
          <leafValues>0.648119509 -0.171471402</leafValues></_>
        <_>
          <internalNodes>0 -1 44 -0.00854942203</internalNodes>
          <leafValues>0.227154434 -0.570479214</leafValues></_>
        <_>
          <internalNodes>0 -1 45 -0.0074765468</internalNodes>
          <leafValues>0.674311936 -0.176168382</leafValues></_>
        <_>
          <internalNodes>0 -1 46 0.000212286512</internalNodes>
          <leafValues>-0.295531601 0.357445896</leafValues></_>
        <_>
          <internalNodes>0 -1 47 0.00858970825</internalNodes>
          <leafValues>0.134161487 -0.876034737</leafValues></_>
        <_>
          <internalNodes>0 -1 48 -0.00431955</internalNodes>
          <leafValues>0.603877366 -0.198009774</leafValues></_>
        <_>
          <internalNodes>0 -1 49 0.000534502207</internalNodes>
          <leafValues>-0.180098832 0.542285442</leafValues></_>
        <_>
          <internalNodes>0 -1 50 -1.15758176e-05</internalNodes>
          <leafValues>0.573995054 -0.199030459</leafValues></_>
        <_>
          <internalNodes>0 -1 51 4.24493483e-05</internalNodes>
          <leafValues>-0.161334828 0.53387934</leafValues></_>
        <_>
          <internalNodes>0 -1 52 -0.000138797841</internalNodes>
          <leafValues>0.54020226 -0.194591224</leafValues></_>
        <_>
          <internalNodes>0 -1 53 -0.00644373056</internalNodes>
          <leafValues>0.614655316 -0.148558244</leafValues></_>
        <_>
          <internalNodes>0 -1 54 0.0580978692</internalNodes>
          <leafValues>0.11966908 -0.898305416</leafValues></_>
        <_>
          <internalNodes>0 -1 55 -0.388075471</internalNodes>
          <leafValues>-0.96786499 0.0644754544</leafValues></_>
        <_>
          <internalNodes>0 -1 56 -0.0614055395</internalNodes>
          <leafValues>0.1449669 -0.603113949</leafValues></_>
        <_>
          <internalNodes>0 -1 57 -0.000112285066</internalNodes>
          <leafValues>0.610884905 -0.161311582</leafValues></_>
        <_>
          <internalNodes>0 -1 58 -0.0261856597</internalNodes>
          <leafValues>0.693668246 -0.147892877</leafValues></_>
        <_>
          <internalNodes>0 -1 59 -0.00347336754</internalNodes>
          <leafValues>0.340328842 -0.310877889</leafValues></_>
        <_>
          <internalNodes>0 -1 60 0.103959315</internalNodes>
          <leafValues>0.17946814 -0.572146654</leafValues></_>
        <_>
          <internalNodes>0 -1 61 -0.0122061819</internalNodes>
          <leafValues>-0.911444187 0.100111321</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>35</maxWeakCount>
      <stageThreshold>-0.711649418</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 62 -0.128578529</internalNodes>
          <leafValues>0.243812531 -0.44665271</leafValues></_>
        <_>
          <internalNodes>0 -1 63 6.43463063e-05</internalNodes>
          <leafValues>-0.491437197 0.242705107</leafValues></_>
        <_>
          <internalNodes>0 -1 64 0.00303860707</internalNodes>
          <leafValues>0.100588284 -0.890790522</leafValues></_>
        <_>
          <internalNodes>0 -1 65 1.17849486e-05</internalNodes>
          <leafValues>-0.125472307 0.65962708</leafValues></_>
        <_>
          <internalNodes>0 -1 65 -4.13642629e-05</internalNodes>
          <leafValues>0.443211168 -0.276957095</leafValues></_>
        <_>
          <internalNodes>0 -1 66 -0.0443005823</internalNodes>
          <leafValues>-0.738812625 0.162483498</leafValues></_>
        <_>
          <internalNodes>0 -1 67 -2.57106876e-05</internalNodes>
          <leafValues>0.359690607 -0.23675999</leafValues></_>
        <_>
          <internalNodes>0 -1 68 -0.00477303192</internalNodes>
          <leafValues>0.640669227 -0.156880572</leafValues></_>
        <_>
          <internalNodes>0 -1 69 0.00293094153</internalNodes>
          <leafValues>0.134126514 -0.81796366</leafValues></_>
        <_>
          <internalNodes>0 -1 70 5.97715116e-05</internalNodes>
          <leafValues>-0.33650592 0.238242358</leafValues></_>
        <_>
          <internalNodes>0 -1 71 -0.00169315294</internalNodes>
          <leafValues>-0.720986545 0.105125666</leafValues></_>
        <_>
          <internalNodes>0 -1 72 -4.88340738e-05</internalNodes>
          <leafValues>0.383819401 -0.242246822</leafValues></_>
        <_>
          <internalNodes>0 -1 73 0.000380425307</internalNodes>
          <leafValues>-0.24695079 0.349540353</leafValues></_>
        <_>
          <internalNodes>0 -1 74 -0.00467177574</internalNodes>
          <leafValues>-0.706029475 0.12006887</leafValues></_>
        <_>
          <internalNodes>0 -1 75 0.00486514717</internalNodes>
          <leafValues>0.0746634454 -0.94791019</leafValues></_>
        <_>
          <internalNodes>0 -1 76 -0.00427224208</internalNodes>
          <leafValues>0.748071969 -0.137326613</leafValues></_>
        <_>
          <internalNodes>0 -1 77 0.00250544352</internalNodes>
          <leafValues>0.124823369 -0.797890127</leafValues></_>
        <_>
          <internalNodes>0 -1 78 8.55974067e-05</internalNodes>
          <leafValues>-0.218476251 0.395088643</leafValues></_>
        <_>
          <internalNodes>0 -1 79 0.0541605502</internalNodes>
          <leafValues>0.110873476 -0.761865497</leafValues></_>
        <_>
          <internalNodes>0 -1 80 1.26386867e-05</internalNodes>
          <leafValues>-0.189350888 0.439577073</leafValues></_>
        <_>
          <internalNodes>0 -1 81 -0.000113912138</internalNodes>
          <leafValues>0.354005128 -0.207799226</leafValues></_>
        <_>
          <internalNodes>0 -1 81 0.000120734483</internalNodes>
          <leafValues>-0.170954362 0.586922646</leafValues></_>
        <_>
          <internalNodes>0 -1 82 -0.000811118283</internalNodes>
          <leafValues>0.4357225 -0.184939668</leafValues></_>
        <_>
          <internalNodes>0 -1 83 -0.0359663516</internalNodes>
          <leafValues>-0.684531093 0.133170649</leafValues></_>
        <_>
          <internalNodes>0 -1 84 1.15004686e-05</internalNodes>
          <leafValues>-0.286423385 0.287819535</leafValues></_>
        <_>
          <internalNodes>0 -1 85 0.00124902721</internalNodes>
          <leafValues>0.158601552 -0.621428788</leafValues></_>
        <_>
          <internalNodes>0 -1 86 0.00817813352</internalNodes>
          <leafValues>-0.150470704 0.63729763</leafValues></_>
        <_>
          <internalNodes>0 -1 87 -9.67476662e-05</internalNodes>
          <leafValues>0.258619428 -0.302061498</leafValues></_>
        <_>
          <internalNodes>0 -1 88 8.28719931e-05</internalNodes>
          <leafValues>-0.258172572 0.333480686</leafValues></_>
        <_>
          <internalNodes>0 -1 89 -0.0107085891</internalNodes>
          <leafValues>0.791986883 -0.0966836438</leafValues></_>
        <_>
          <internalNodes>0 -1 90 1.30901317e-05</internalNodes>
          <leafValues>-0.15083535 0.439734995</leafValues></_>
        <_>
          <internalNodes>0 -1 91 -0.0265615471</internalNodes>
          <leafValues>0.564306796 -0.130551964</leafValues></_>
        <_>
          <internalNodes>0 -1 92 -0.000500925351</internalNodes>
          <leafValues>0.510323942 -0.194438517</leafValues></_>
        <_>
          <internalNodes>0 -1 93 -0.00181769382</internalNodes>
          <leafValues>-0.825102627 0.119502142</leafValues></_>
        <_>
          <internalNodes>0 -1 94 0.0113225654</internalNodes>
          <leafValues>0.0805704892 -0.778347969</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>35</maxWeakCount>
      <stageThreshold>0.0117511004</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 95 -0.103531256</internalNodes>
          <leafValues>-0.377245516 0.654964924</leafValues></_>
        <_>
          <internalNodes>0 -1 96 0.00640489673</internalNodes>
          <leafValues>-0.709404409 0.254138887</leafValues></_>
        <_>
          <internalNodes>0 -1 97 -0.0010579587</internalNodes>
          <leafValues>0.168521076 -0.582166612</leafValues></_>
        <_>
          <internalNodes>0 -1 98 0.00274612848</internalNodes>
          <leafValues>0.125208274 -0.659991384</leafValues></_>
        <_>
          <internalNodes>0 -1 99 1.1592675e-05</internalNodes>
          <leafValues>-0.211624295 0.424139649</leafValues></_>
        <_>
          <internalNodes>0 -1 100 -0.00447381474</internalNodes>
          <leafValues>-0.64831543 0.137912795</leafValues></_>
        <_>
          <internalNodes>0 -1 101 -0.00451589236</internalNodes>
          <leafValues>0.584421396 -0.168796793</leafValues></_>
        <_>
          <internalNodes>0 -1 102 1.18676662e-05</internalNodes>
          <leafValues>-0.260057867 0.378140241</leafValues></_>
        <_>
          <internalNodes>0 -1 103 0.0166605711</internalNodes>
          <leafValues>-0.167691529 0.595119178</leafValues></_>
        <_>
          <internalNodes>0 -1 104 0.00967584923</internalNodes>
          <leafValues>-0.571347773 0.228682309</leafValues></_>
        <_>
          <internalNodes>0 -1 105 -0.0464360751</internalNodes>
          <leafValues>-0.784699619 0.090349786</leafValues></_>
        <_>
          <internalNodes>0 -1 106 5.16714936e-05</internalNodes>
          <leafValues>-0.286327273 0.265212655</leafValues></_>
        <_>
          <internalNodes>0 -1 107 0.000737713184</internalNodes>
          <leafValues>0.128656849 -0.628926933</leafValues></_>
        <_>
          <internalNodes>0 -1 108 0.00582804251</internalNodes>
          <leafValues>0.0811071023 -0.796696186</leafValues></_>
        <_>
          <internalNodes>0 -1 109 0.000237743865</internalNodes>
          <leafValues>-0.187403232 0.437744707</leafValues></_>
        <_>
          <internalNodes>0 -1 110 0.009796625</internalNodes>
          <leafValues>0.213636354 -0.355736166</leafValues></_>
        <_>
          <internalNodes>0 -1 111 -4.91757964e-05</internalNodes>
          <leafValues>0.402316719 -0.198625043</leafValues></_>
        <_>
          <internalNodes>0 -1 112 -5.01456088e-05</internalNodes>
          <leafValues>0.598169506 -0.133611351</leafValues></_>
        <_>
          <internalNodes>0 -1 113 6.83891485e-05</internalNodes>
          <leafValues>-0.203776032 0.382100135</leafValues></_>
        <_>
          <internalNodes>0 -1 114 -0.00601499714</internalNodes>
          <leafValues>-0.542109907 0.147274479</leafValues></_>
        <_>
          <internalNodes>0 -1 115 -0.00052877632</internalNodes>
          <leafValues>0.502420664 -0.158550784</leafValues></_>
        <_>
          <internalNodes>0 -1 115 6.80799858e-05</internalNodes>
          <leafValues>-0.194040313 0.361972064</leafValues></_>
        <_>
          <internalNodes>0 -1 116 0.00798097812</internalNodes>
          <leafValues>0.103957176 -0.844923317</leafValues></_>
        <_>
          <internalNodes>0 -1 117 0.00182298548</internalNodes>
          <leafValues>0.0515221246 -0.97579211</leafValues></_>
        <_>
          <internalNodes>0 -1 118 -0.00133592554</internalNodes>
          <leafValues>-0.855625272 0.061962489</leafValues></_>
        <_>
          <internalNodes>0 -1 119 4.03084778e-05</internalNodes>
          <leafValues>0.194852084 -0.382247716</leafValues></_>
        <_>
          <internalNodes>0 -1 120 0.0025716119</internalNodes>
          <leafValues>0.118893035 -0.683786511</leafValues></_>
        <_>
          <internalNodes>0 -1 50 -4.42034725e-05</internalNodes>
          <leafValues>0.41103223 -0.210238516</leafValues></_>
        <_>
          <internalNodes>0 -1 121 0.00202974817</internalNodes>
          <leafValues>-0.153897315 0.543720841</leafValues></_>
        <_>
          <internalNodes>0 -1 122 -0.325764298</internalNodes>
          <leafValues>-0.821278512 0.10041897</leafValues></_>
        <_>
          <internalNodes>0 -1 123 4.19305507e-05</internalNodes>
          <leafValues>-0.264981151 0.302403539</leafValues></_>
        <_>
          <internalNodes>0 -1 95 -0.0952555239</internalNodes>
          <leafValues>-0.629773259 0.138726175</leafValues></_>
        <_>
          <internalNodes>0 -1 124 -0.000666804262</internalNodes>
          <leafValues>0.355166554 -0.268486142</leafValues></_>
        <_>
          <internalNodes>0 -1 125 6.24356908e-05</internalNodes>
          <leafValues>-0.240887538 0.324590415</leafValues></_>
        <_>
          <internalNodes>0 -1 47 0.00380158098</internalNodes>
          <leafValues>0.133341953 -0.621112466</leafValues></_>
      </weakClassifiers></_>
  </stages>
  <features>
    <_>
      <rects>
        <_>18 7 8 4 -1.</_>
        <_>22 7 4 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 8 6 2 -1.</_>
        <_>6 8 3 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 24 18 -1.</_>
        <_>2 6 24 6 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 27 13 -1.</_>
        <_>9 4 9 13 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 6 12 6 -1.</_>
        <_>9 8 12 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 16 6 4 -1.</_>
        <_>9 16 3 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 2 15 15 -1.</_>
        <_>7 7 15 5 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 9 10 2 -1.</_>
        <_>5 9 5 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 8 3 3 -1.</_>
        <_>17 9 3 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 7 10 2 -1.</_>
        <_>23 7 5 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 18 6 2 -1.</_>
        <_>20 18 3 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 9 7 3 -1.</_>
        <_>11 10 7 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 15 4 2 -1.</_>
        <_>23 15 2 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 15 6 2 -1.</_>
        <_>4 15 3 1 2.</_>
        <_>7 16 3 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 19 1 4 -1.</_>
        <_>12 21 1 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 1 1 6 -1.</_>
        <_>15 4 1 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 11 6 6 -1.</_>
        <_>9 11 3 6 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 16 10 1 -1.</_>
        <_>8 16 5 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 14 1 3 -1.</_>
        <_>23 15 1 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 8 21 1 -1.</_>
        <_>7 8 7 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 12 2 4 -1.</_>
        <_>20 12 1 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 7 1 6 -1.</_>
        <_>19 10 1 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 13 2 3 -1.</_>
        <_>27 13 1 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 15 10 -1.</_>
        <_>0 6 15 5 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 13 3 1 -1.</_>
        <_>2 13 1 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 5 6 6 -1.</_>
        <_>13 5 2 6 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 5 27 19 -1.</_>
        <_>9 5 9 19 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 27 19 -1.</_>
        <_>10 0 9 19 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 18 4 1 -1.</_>
        <_>7 18 2 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 9 2 4 -1.</_>
        <_>8 11 2 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 8 15 3 -1.</_>
        <_>17 8 5 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 0 9 9 -1.</_>
        <_>6 0 3 9 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 28 16 -1.</_>
        <_>0 1 14 8 2.</_>
        <_>14 9 14 8 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 17 5 2 -1.</_>
        <_>12 18 5 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 0 8 12 -1.</_>
        <_>17 6 8 6 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 13 6 2 -1.</_>
        <_>20 13 2 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 16 4 4 -1.</_>
        <_>8 16 2 2 2.</_>
        <_>10 18 2 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 4 3 20 -1.</_>
        <_>13 14 3 10 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 16 4 2 -1.</_>
        <_>19 17 4 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 10 2 3 -1.</_>
        <_>27 10 1 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 10 8 1 -1.</_>
        <_>19 10 4 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 11 2 3 -1.</_>
        <_>25 11 1 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 4 9 4 -1.</_>
        <_>19 4 3 4 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 15 2 2 -1.</_>
        <_>1 15 1 1 2.</_>
        <_>2 16 1 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 8 12 3 -1.</_>
        <_>7 8 6 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 18 15 3 -1.</_>
        <_>11 19 15 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 14 6 3 -1.</_>
        <_>6 14 2 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 4 6 11 -1.</_>
        <_>13 4 2 11 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 16 16 3 -1.</_>
        <_>8 17 16 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 12 1 -1.</_>
        <_>6 2 6 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 11 2 1 -1.</_>
        <_>1 11 1 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 11 2 1 -1.</_>
        <_>25 11 1 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 19 2 2 -1.</_>
        <_>13 20 2 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 17 12 3 -1.</_>
        <_>8 18 12 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 18 23 -1.</_>
        <_>6 0 6 23 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 27 19 -1.</_>
        <_>9 2 9 19 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 2 27 18 -1.</_>
        <_>10 2 9 18 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 15 1 2 -1.</_>
        <_>15 16 1 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 12 20 6 -1.</_>
        <_>7 14 20 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 6 1 9 -1.</_>
        <_>12 9 1 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 6 7 18 -1.</_>
        <_>8 15 7 9 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 6 7 18 -1.</_>
        <_>9 15 7 9 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 8 27 15 -1.</_>
        <_>10 8 9 15 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 8 1 6 -1.</_>
        <_>14 11 1 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 3 2 12 -1.</_>
        <_>16 3 1 12 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 10 2 1 -1.</_>
        <_>5 10 1 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 3 15 -1.</_>
        <_>1 5 3 5 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 14 2 5 -1.</_>
        <_>7 14 1 5 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 19 6 3 -1.</_>
        <_>13 20 6 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 4 3 12 -1.</_>
        <_>12 4 1 12 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 9 3 2 -1.</_>
        <_>19 10 3 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 3 3 10 -1.</_>
        <_>12 3 1 10 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 15 4 1 -1.</_>
        <_>22 15 2 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 8 1 6 -1.</_>
        <_>8 10 1 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 6 9 18 -1.</_>
        <_>12 15 9 9 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 9 9 3 -1.</_>
        <_>8 9 3 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 21 4 3 -1.</_>
        <_>12 22 4 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 7 14 2 -1.</_>
        <_>0 8 14 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 16 2 4 -1.</_>
        <_>27 16 1 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 5 10 19 -1.</_>
        <_>15 5 5 19 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 15 2 3 -1.</_>
        <_>7 15 1 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 9 2 3 -1.</_>
        <_>3 9 1 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 1 12 3 -1.</_>
        <_>20 1 4 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 0 3 15 -1.</_>
        <_>24 5 3 5 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 10 2 6 -1.</_>
        <_>18 10 1 6 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 9 6 6 -1.</_>
        <_>18 9 2 6 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 4 6 8 -1.</_>
        <_>11 8 6 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 10 2 9 -1.</_>
        <_>8 10 1 9 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 8 2 4 -1.</_>
        <_>27 8 1 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 20 10 3 -1.</_>
        <_>10 21 10 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 10 3 1 -1.</_>
        <_>24 10 1 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 8 5 9 -1.</_>
        <_>11 11 5 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 12 11 2 -1.</_>
        <_>9 13 11 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 6 2 9 -1.</_>
        <_>13 6 1 9 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 2 6 14 -1.</_>
        <_>14 2 2 14 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 8 27 16 -1.</_>
        <_>1 16 27 8 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 7 10 4 -1.</_>
        <_>23 7 5 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 7 12 1 -1.</_>
        <_>6 7 6 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 8 24 2 -1.</_>
        <_>3 9 24 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 1 2 7 -1.</_>
        <_>9 1 1 7 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 11 9 1 -1.</_>
        <_>7 11 3 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 0 12 3 -1.</_>
        <_>22 0 6 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 15 6 1 -1.</_>
        <_>8 15 2 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 5 6 8 -1.</_>
        <_>10 9 6 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 8 14 11 -1.</_>
        <_>19 8 7 11 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 10 6 12 -1.</_>
        <_>21 14 6 4 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 9 3 2 -1.</_>
        <_>8 10 3 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 10 10 2 -1.</_>
        <_>10 10 5 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 10 6 5 -1.</_>
        <_>8 10 2 5 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 3 6 3 -1.</_>
        <_>7 3 3 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 11 12 11 -1.</_>
        <_>19 11 4 11 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 15 2 4 -1.</_>
        <_>18 15 1 2 2.</_>
        <_>19 17 1 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 17 2 1 -1.</_>
        <_>22 17 1 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 11 4 3 -1.</_>
        <_>3 11 2 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 5 9 18 -1.</_>
        <_>10 14 9 9 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 14 4 2 -1.</_>
        <_>1 14 2 1 2.</_>
        <_>3 15 2 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 9 8 4 -1.</_>
        <_>4 9 4 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 12 3 2 -1.</_>
        <_>15 12 1 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 8 3 5 -1.</_>
        <_>15 8 1 5 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 22 18 2 -1.</_>
        <_>6 22 6 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 6 10 2 -1.</_>
        <_>1 6 5 1 2.</_>
        <_>6 7 5 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 16 4 8 -1.</_>
        <_>24 16 2 4 2.</_>
        <_>26 20 2 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 3 27 12 -1.</_>
        <_>0 7 27 4 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 10 1 3 -1.</_>
        <_>9 11 1 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 14 8 10 -1.</_>
        <_>15 19 8 5 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 15 2 8 -1.</_>
        <_>20 15 1 8 2.</_>
      </rects>
      <tilted>0</tilted></_>
  </features>
</cascade>
</opencv_storage>
