<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="it">
<context>
    <name>FootDefinitions</name>
    <message>
        <source>Foot length</source>
        <translation>Lunghezza del piede</translation>
    </message>
    <message>
        <source>From the pternion (rearmost heel point, P4) to the tip of the longest toe, parallel to the foot axis (P4 to the tip of the second toe, P3); standing, weight on both feet.</source>
        <translation>Dal pternion (punto più posteriore del tallone, P4) alla punta del dito più lungo, parallelamente all&apos;asse del piede (da P4 alla punta del secondo dito, P3); in piedi, peso su entrambi i piedi.</translation>
    </message>
    <message>
        <source>Foot width</source>
        <translation>Larghezza del piede</translation>
    </message>
    <message>
        <source>Distance across the foot axis between the metatarsale tibiale (P1, 1st metatarsal head) and the metatarsale fibulare (P2, 5th metatarsal head).</source>
        <translation>Distanza, perpendicolare all&apos;asse del piede, tra il metatarsale tibiale (P1, testa del 1° metatarso) e il metatarsale fibulare (P2, testa del 5° metatarso).</translation>
    </message>
    <message>
        <source>Ball girth</source>
        <translation>Circonferenza metatarsale</translation>
    </message>
    <message>
        <source>Tape round the foot over the metatarsale tibiale (P1) and fibulare (P2), in the plane through P1, P2 and the dorsal point P5; the tape bridges the arch (convex hull of the section).</source>
        <translation>Metro a nastro attorno al piede sul metatarsale tibiale (P1) e fibulare (P2), nel piano per P1, P2 e il punto dorsale P5; il nastro scavalca l&apos;arco (inviluppo convesso della sezione).</translation>
    </message>
    <message>
        <source>Instep girth</source>
        <translation>Circonferenza del collo del piede</translation>
    </message>
    <message>
        <source>Shortest tape through the instep point (P6, dorsal prominence of the middle cuneiform) and round the sole, across the foot axis (convex hull of the section).</source>
        <translation>Nastro più corto che passa per il punto del collo del piede (P6, prominenza dorsale del cuneiforme intermedio) e attorno alla pianta, trasversale all&apos;asse del piede (inviluppo convesso della sezione).</translation>
    </message>
    <message>
        <source>Short heel girth</source>
        <translation>Circonferenza corta del tallone</translation>
    </message>
    <message>
        <source>Tape round the back of the heel (P4) and over the ankle-instep junction (P8), in the plane through P4 and P8 across the foot axis.</source>
        <translation>Nastro attorno al retro del tallone (P4) e sulla giunzione caviglia-collo del piede (P8), nel piano per P4 e P8 trasversale all&apos;asse del piede.</translation>
    </message>
    <message>
        <source>Height of metatarsus</source>
        <translation>Altezza del metatarso</translation>
    </message>
    <message>
        <source>Height above the platform of the dorsal point over the metatarsal heads (P5).</source>
        <translation>Altezza sopra la piattaforma del punto dorsale sopra le teste metatarsali (P5).</translation>
    </message>
    <message>
        <source>Height of tarsus</source>
        <translation>Altezza del tarso</translation>
    </message>
    <message>
        <source>Height above the platform of the instep point (P6).</source>
        <translation>Altezza sopra la piattaforma del punto del collo del piede (P6).</translation>
    </message>
    <message>
        <source>Height of talus</source>
        <translation>Altezza dell&apos;astragalo</translation>
    </message>
    <message>
        <source>Height above the platform of the highest point of the talus region (P7).</source>
        <translation>Altezza sopra la piattaforma del punto più alto della regione dell&apos;astragalo (P7).</translation>
    </message>
    <message>
        <source>Metatarsale tibiale</source>
        <translation>Metatarsale tibiale</translation>
    </message>
    <message>
        <source>Most medial prominence of the 1st metatarsal head.</source>
        <translation>Prominenza più mediale della testa del 1° metatarso.</translation>
    </message>
    <message>
        <source>Metatarsale fibulare</source>
        <translation>Metatarsale fibulare</translation>
    </message>
    <message>
        <source>Most lateral prominence of the 5th metatarsal head.</source>
        <translation>Prominenza più laterale della testa del 5° metatarso.</translation>
    </message>
    <message>
        <source>Tip of the second toe</source>
        <translation>Punta del secondo dito</translation>
    </message>
    <message>
        <source>Front end of the foot axis.</source>
        <translation>Estremità anteriore dell&apos;asse del piede.</translation>
    </message>
    <message>
        <source>Pternion</source>
        <translation>Pternion</translation>
    </message>
    <message>
        <source>Rearmost point of the heel; rear end of the foot axis.</source>
        <translation>Punto più posteriore del tallone; estremità posteriore dell&apos;asse del piede.</translation>
    </message>
    <message>
        <source>Metatarsus point</source>
        <translation>Punto del metatarso</translation>
    </message>
    <message>
        <source>Dorsal point over the metatarsal heads (height H1).</source>
        <translation>Punto dorsale sopra le teste metatarsali (altezza H1).</translation>
    </message>
    <message>
        <source>Instep point</source>
        <translation>Punto del collo del piede</translation>
    </message>
    <message>
        <source>Dorsal prominence of the middle cuneiform (height H2, instep girth).</source>
        <translation>Prominenza dorsale del cuneiforme intermedio (altezza H2, circonferenza del collo del piede).</translation>
    </message>
    <message>
        <source>Talus point</source>
        <translation>Punto dell&apos;astragalo</translation>
    </message>
    <message>
        <source>Highest point of the talus region (height H3).</source>
        <translation>Punto più alto della regione dell&apos;astragalo (altezza H3).</translation>
    </message>
    <message>
        <source>Ankle-instep junction</source>
        <translation>Giunzione caviglia-collo del piede</translation>
    </message>
    <message>
        <source>Where the instep meets the front of the leg (short heel girth).</source>
        <translation>Dove il collo del piede incontra la parte anteriore della gamba (circonferenza corta del tallone).</translation>
    </message>
    <message>
        <source>Tip of the longest toe</source>
        <translation>Punta del dito più lungo</translation>
    </message>
    <message>
        <source>Front end of the foot length.</source>
        <translation>Estremità anteriore della lunghezza del piede.</translation>
    </message>
</context>
<context>
    <name>Measurement</name>
    <message numerus="yes">
        <source> (%n warning(s))</source>
        <translation>
            <numerusform> (%n avviso)</numerusform>
            <numerusform> (%n avvisi)</numerusform>
        </translation>
    </message>
    <message>
        <source>Unknown landmark &apos;%1&apos;; known landmarks: %2.</source>
        <translation>Punto di repere &apos;%1&apos; sconosciuto; punti noti: %2.</translation>
    </message>
    <message>
        <source>Unknown measurement &apos;%1&apos;; known measurements: %2.</source>
        <translation>Misura &apos;%1&apos; sconosciuta; misure note: %2.</translation>
    </message>
    <message>
        <source>Landmarks: P3 (second toe tip) and P4 (pternion) are on one vertical line, so they define no foot axis. Move one of them along the foot.</source>
        <translation>Punti di repere: P3 (punta del secondo dito) e P4 (pternion) sono sulla stessa verticale e quindi non definiscono un asse del piede. Spostane uno lungo il piede.</translation>
    </message>
    <message>
        <source>Landmark %1: the new position is not a finite point. Place it on the mesh.</source>
        <translation>Punto di repere %1: la nuova posizione non è un punto finito. Posizionalo sulla mesh.</translation>
    </message>
    <message>
        <source>landmarks.json: &apos;%1&apos; is not an array [x, y, z] of numbers (mm). Fix or remove the file to start from the detected landmarks.</source>
        <translation>landmarks.json: &apos;%1&apos; non è un array [x, y, z] di numeri (mm). Correggi o elimina il file per ripartire dai punti rilevati.</translation>
    </message>
    <message>
        <source>measurements.json: override &apos;%1&apos; is not a positive number of mm. Fix or remove it.</source>
        <translation>measurements.json: il valore inserito &apos;%1&apos; non è un numero positivo di mm. Correggilo o rimuovilo.</translation>
    </message>
</context>
<context>
    <name>RigCalibration</name>
    <message>
        <source>Last calibration (%1) %2: %3</source>
        <translation>Ultima calibrazione (%1) %2: %3</translation>
    </message>
    <message>
        <source>tower block</source>
        <translation>blocco a torre</translation>
    </message>
    <message>
        <source>line grid</source>
        <translation>modello a linee</translation>
    </message>
    <message>
        <source>The saved calibration has no date; calibrate the rig again (Ctrl+Shift+K).</source>
        <translation>La calibrazione salvata non ha data; calibrate di nuovo il sistema (Ctrl+Maiusc+K).</translation>
    </message>
    <message>
        <source>The calibration is %1 days old (more than %2); calibrate the rig again (Ctrl+Shift+K).</source>
        <translation>La calibrazione risale a %1 giorni fa (più di %2); calibrate di nuovo il sistema (Ctrl+Maiusc+K).</translation>
    </message>
    <message>
        <source>%1 is not in the saved calibration; calibrate the rig again (Ctrl+Shift+K).</source>
        <translation>%1 non è nella calibrazione salvata; calibrate di nuovo il sistema (Ctrl+Maiusc+K).</translation>
    </message>
    <message>
        <source>%1 was replaced (serial %2, calibrated %3); calibrate the rig again (Ctrl+Shift+K).</source>
        <translation>%1 è stata sostituita (numero di serie %2, calibrata: %3); calibrate di nuovo il sistema (Ctrl+Maiusc+K).</translation>
    </message>
</context>
<context>
    <name>Stages</name>
    <message>
        <source>Load mesh</source>
        <translation>Carica mesh</translation>
    </message>
    <message>
        <source>no mesh file chosen: open a mesh (STL, PLY or OBJ)</source>
        <translation>nessun file mesh selezionato: apri una mesh (STL, PLY o OBJ)</translation>
    </message>
    <message>
        <source>reading %1</source>
        <translation>lettura di %1</translation>
    </message>
    <message>
        <source>%1 triangles, area %2 cm², %3, %4 boundary edges</source>
        <translation>%1 triangoli, area %2 cm², %3, %4 spigoli di bordo</translation>
    </message>
    <message>
        <source>watertight, volume %1 cm³</source>
        <translation>chiusa, volume %1 cm³</translation>
    </message>
    <message>
        <source>not watertight</source>
        <translation>non chiusa</translation>
    </message>
    <message>
        <source>Check mesh</source>
        <translation>Verifica mesh</translation>
    </message>
    <message>
        <source>%1 cameras averaged, %2 valid depth pixels</source>
        <translation>%1 telecamere mediate, %2 pixel di profondità validi</translation>
    </message>
    <message>
        <source>Average depth frames</source>
        <translation>Calcola la media dei fotogrammi di profondità</translation>
    </message>
    <message>
        <source>no capture: open a session or capture one</source>
        <translation>nessuna acquisizione: apri una sessione o eseguine una</translation>
    </message>
    <message>
        <source>min_valid_mm must be below max_valid_mm</source>
        <translation>min_valid_mm deve essere inferiore a max_valid_mm</translation>
    </message>
    <message>
        <source>Measure foot</source>
        <translation>Misura il piede</translation>
    </message>
    <message>
        <source>ball_from_fraction (%1) must be smaller than ball_to_fraction (%2)</source>
        <translation>ball_from_fraction (%1) deve essere minore di ball_to_fraction (%2)</translation>
    </message>
    <message>
        <source>min_foot_length_mm (%1) must be smaller than max_foot_length_mm (%2)</source>
        <translation>min_foot_length_mm (%1) deve essere minore di max_foot_length_mm (%2)</translation>
    </message>
    <message>
        <source>talus_fraction (%1) must be smaller than instep_fraction (%2): the talus point lies behind the instep point</source>
        <translation>talus_fraction (%1) deve essere minore di instep_fraction (%2): il punto dell&apos;astragalo si trova dietro il punto del collo del piede</translation>
    </message>
    <message>
        <source>finding landmarks</source>
        <translation>ricerca dei punti di repere</translation>
    </message>
    <message>
        <source>%1 foot: chosen in the options</source>
        <translation>piede %1: scelto nelle opzioni</translation>
    </message>
    <message>
        <source>measuring girths</source>
        <translation>misurazione delle circonferenze</translation>
    </message>
    <message>
        <source>%1 clouds, %2 points</source>
        <translation>%1 nuvole di punti, %2 punti</translation>
    </message>
    <message>
        <source>Depth to clouds (band-pass)</source>
        <translation>Converti la profondità in nuvole di punti (passa-banda)</translation>
    </message>
    <message>
        <source>z_min_mm must be below z_max_mm</source>
        <translation>z_min_mm deve essere inferiore a z_max_mm</translation>
    </message>
    <message>
        <source>tower calibration of %1 cameras, mean residual %2 mm (%3)</source>
        <translation>calibrazione con la torre di %1 telecamere, residuo medio %2 mm (%3)</translation>
    </message>
    <message>
        <source>Tower-block calibration</source>
        <translation>Calibrazione con blocco a torre</translation>
    </message>
    <message>
        <source>min_radius_px must be below max_radius_px</source>
        <translation>min_radius_px deve essere inferiore a max_radius_px</translation>
    </message>
    <message>
        <source>Apply the calibration</source>
        <translation>Applica la calibrazione</translation>
    </message>
    <message>
        <source>Left foot</source>
        <translation>Piede sinistro</translation>
    </message>
    <message>
        <source>Right foot</source>
        <translation>Piede destro</translation>
    </message>
    <message>
        <source>%1: %2 of %3 depth pixels removed (IR threshold %4)</source>
        <translation>%1: %2 pixel di profondità su %3 rimossi (soglia IR %4)</translation>
    </message>
    <message>
        <source>Reflection filter: camera %1 has no IR image of %2 x %3 pixels to go with its depth; capture the IR frames or turn the filter off.</source>
        <translation>Filtro dei riflessi: la telecamera %1 non ha un&apos;immagine IR di %2 x %3 pixel da associare alla profondità; acquisisci i fotogrammi IR o disattiva il filtro.</translation>
    </message>
    <message>
        <source>Reflection filter (IR Otsu mask)</source>
        <translation>Filtro dei riflessi (maschera IR di Otsu)</translation>
    </message>
    <message>
        <source>opening_kernel_px must be odd</source>
        <translation>opening_kernel_px deve essere dispari</translation>
    </message>
    <message>
        <source>Stand the foot on the platform</source>
        <translation>Appoggia il piede sulla piattaforma</translation>
    </message>
    <message>
        <source>Fill the top and the sole</source>
        <translation>Riempi il dorso e la pianta</translation>
    </message>
    <message>
        <source>%1 points on top, %2 under the sole</source>
        <translation>%1 punti sul dorso, %2 sotto la pianta</translation>
    </message>
    <message>
        <source>Poisson mesh</source>
        <translation>Mesh di Poisson</translation>
    </message>
    <message>
        <source>Hoppe surface</source>
        <translation>Superficie di Hoppe</translation>
    </message>
    <message>
        <source>HSI segmentation</source>
        <translation>Segmentazione HSI</translation>
    </message>
    <message>
        <source>Line-grid calibration</source>
        <translation>Calibrazione con griglia di linee</translation>
    </message>
    <message>
        <source>Reconstruction by projection</source>
        <translation>Ricostruzione per proiezione</translation>
    </message>
    <message>
        <source>Surface voxels of one foot</source>
        <translation>Voxel di superficie di un piede</translation>
    </message>
    <message>
        <source>Load point clouds</source>
        <translation>Carica le nuvole di punti</translation>
    </message>
    <message>
        <source>choose the cloud files (PLY or PCD), one per view</source>
        <translation>scegli i file delle nuvole (PLY o PCD), uno per vista</translation>
    </message>
    <message>
        <source>There is no %1 foot in this capture (the registration&apos;s &apos;feet&apos; option leaves it out).</source>
        <translation>In questa acquisizione non c&apos;è il piede %1 (l&apos;opzione &apos;piedi&apos; della registrazione lo esclude).</translation>
    </message>
    <message>
        <source>Calibrate the camera (chessboard)</source>
        <translation>Calibra la fotocamera (scacchiera)</translation>
    </message>
    <message>
        <source>Dense matching along the epipolar lines</source>
        <translation>Corrispondenza densa lungo le linee epipolari</translation>
    </message>
    <message>
        <source>Scale from the marker</source>
        <translation>Scala dal marcatore</translation>
    </message>
    <message>
        <source>Reconstruct from two photos</source>
        <translation>Ricostruisci da due foto</translation>
    </message>
    <message>
        <source>Measure the wound</source>
        <translation>Misura la ferita</translation>
    </message>
    <message>
        <source>Mesh the wound region</source>
        <translation>Crea la mesh della regione della ferita</translation>
    </message>
    <message>
        <source>Load wound photo</source>
        <translation>Carica la foto della ferita</translation>
    </message>
    <message>
        <source>Wound segmentation</source>
        <translation>Segmentazione della ferita</translation>
    </message>
    <message>
        <source>loading the wound knowledge</source>
        <translation>caricamento della conoscenza sulle ferite</translation>
    </message>
    <message>
        <source>segmenting (%1)</source>
        <translation>segmentazione (%1)</translation>
    </message>
    <message>
        <source>no wound found; check the photo or draw the outline</source>
        <translation>nessuna ferita trovata; controlla la foto o disegna il contorno</translation>
    </message>
    <message>
        <source>Tissue classes and WBP score</source>
        <translation>Classi di tessuto e punteggio WBP</translation>
    </message>
    <message>
        <source>classifying wound tissue</source>
        <translation>classificazione dei tessuti della ferita</translation>
    </message>
    <message>
        <source>Tissue classes and WBP score of the wound</source>
        <translation>Classi di tessuto e punteggio WBP della ferita</translation>
    </message>
    <message>
        <source>classifying the wound bed&apos;s tissue</source>
        <translation>classificazione dei tessuti del letto della ferita</translation>
    </message>
    <message>
        <source>loading the wound network</source>
        <translation>caricamento della rete di segmentazione delle ferite</translation>
    </message>
    <message>
        <source>%1; the feet are meshed from the visual hull only</source>
        <translation>%1; i piedi sono ricostruiti solo dall&apos;inviluppo visivo</translation>
    </message>
    <message>
        <source>fusion with the RGB-D clouds is off (rgbd.fuse)</source>
        <translation>la fusione con le nuvole RGB-D è disattivata (rgbd.fuse)</translation>
    </message>
    <message>
        <source>no session folder, so no RGB-D clouds</source>
        <translation>nessuna cartella di sessione, quindi nessuna nuvola RGB-D</translation>
    </message>
    <message>
        <source>the session has no RGB-D clouds (session.json &quot;rgbd&quot;.&quot;clouds&quot;)</source>
        <translation>la sessione non ha nuvole RGB-D (session.json &quot;rgbd&quot;.&quot;clouds&quot;)</translation>
    </message>
    <message>
        <source>RGB-D cloud of %1 not usable: %2</source>
        <translation>nuvola RGB-D di %1 non utilizzabile: %2</translation>
    </message>
    <message>
        <source>the RGB-D clouds could not be registered (%1); check that they are in the platform&apos;s world frame, in mm</source>
        <translation>non è stato possibile registrare le nuvole RGB-D (%1); verificare che siano nel sistema di riferimento mondo della piattaforma, in mm</translation>
    </message>
    <message>
        <source>%1 RGB-D views, %2 points; registered feet: left %3, right %4 points</source>
        <translation>%1 viste RGB-D, %2 punti; piedi registrati: sinistro %3, destro %4 punti</translation>
    </message>
    <message>
        <source>RGB-D clouds of the session</source>
        <translation>Nuvole RGB-D della sessione</translation>
    </message>
    <message>
        <source>%1 foot: %2; meshed from the visual hull only</source>
        <translation>piede %1: %2; ricostruito solo dall&apos;inviluppo visivo</translation>
    </message>
    <message>
        <source>only %1 RGB-D points</source>
        <translation>solo %1 punti RGB-D</translation>
    </message>
    <message>
        <source>the RGB-D points have no normals</source>
        <translation>i punti RGB-D non hanno normali</translation>
    </message>
    <message>
        <source>overlap %1 %, residual %2 mm, correction %3 mm / %4 deg</source>
        <translation>sovrapposizione %1 %, residuo %2 mm, correzione %3 mm / %4°</translation>
    </message>
    <message>
        <source>the RGB-D points do not fit the hull (%1; limits: overlap %2 %, residual %3 mm, %4 mm, %5 deg): the clouds are probably in another frame or of another foot; check the RGB-D calibration</source>
        <translation>i punti RGB-D non corrispondono all&apos;inviluppo (%1; limiti: sovrapposizione %2 %, residuo %3 mm, %4 mm, %5°): le nuvole sono probabilmente in un altro sistema di riferimento o di un altro piede; verificare la calibrazione RGB-D</translation>
    </message>
    <message>
        <source>%1 foot fused: %2 depth points + %3 of %4 hull points, %5 hull points in seen free space dropped (%6)</source>
        <translation>piede %1 fuso: %2 punti di profondità + %3 di %4 punti dell&apos;inviluppo, %5 punti dell&apos;inviluppo nello spazio libero osservato scartati (%6)</translation>
    </message>
    <message>
        <source>Fuse RGB-D and hull</source>
        <translation>Fusione RGB-D e inviluppo</translation>
    </message>
    <message>
        <source>fine_correspondence_mm must not exceed coarse_correspondence_mm</source>
        <translation>fine_correspondence_mm non deve superare coarse_correspondence_mm</translation>
    </message>
    <message>
        <source>%1 foot: hull only (%2)</source>
        <translation>piede %1: solo inviluppo (%2)</translation>
    </message>
    <message>
        <source>Foot surface</source>
        <translation>Superficie del piede</translation>
    </message>
    <message>
        <source>final surface reprojected into %1 views: IoU min %2</source>
        <translation>superficie finale riproiettata in %1 viste: IoU min %2</translation>
    </message>
    <message>
        <source>Surface reprojection IoU</source>
        <translation>IoU di riproiezione della superficie</translation>
    </message>
    <message>
        <source>; saved by the calibration wizard on %1</source>
        <translation>; salvata dall&apos;assistente di calibrazione il %1</translation>
    </message>
    <message>
        <source>; computed from the session&apos;s tower frames</source>
        <translation>; calcolata dalle immagini del blocco a torre della sessione</translation>
    </message>
    <message>
        <source>Rig calibration (tower block)</source>
        <translation>Calibrazione del sistema (blocco a torre)</translation>
    </message>
    <message>
        <source>choose the session folder (option &apos;session&apos;)</source>
        <translation>scegliete la cartella della sessione (opzione &apos;session&apos;)</translation>
    </message>
    <message>
        <source>Bundle adjustment of all photos</source>
        <translation>Compensazione a fasci (bundle adjustment) di tutte le foto</translation>
    </message>
    <message>
        <source>%1 clouds, %2 points; files in %3 (inferred from their extent)</source>
        <translation>%1 nuvole, %2 punti; file in %3 (dedotto dalla loro estensione)</translation>
    </message>
    <message>
        <source>%1 clouds, %2 points; files in %3 (given)</source>
        <translation>%1 nuvole, %2 punti; file in %3 (indicato)</translation>
    </message>
    <message>
        <source>left</source>
        <translation>sinistro</translation>
    </message>
    <message>
        <source>right</source>
        <translation>destro</translation>
    </message>
    <message>
        <source>%1: value %2%4, limit %3%4</source>
        <translation>%1: valore %2%4, limite %3%4</translation>
    </message>
    <message>
        <source>The left and right foot lengths differ by %1 mm (more than %2 mm): check the capture or the landmarks of both feet</source>
        <translation>Le lunghezze del piede sinistro e destro differiscono di %1 mm (più di %2 mm): controllare l&apos;acquisizione o i punti di repere di entrambi i piedi</translation>
    </message>
    <message>
        <source>%1 foot: %2 / foot length is %3, below the adult range (at least %4): check the mesh and the landmarks</source>
        <translation>piede %1: %2 / lunghezza del piede è %3, sotto l&apos;intervallo adulto (almeno %4): controllare la mesh e i punti di repere</translation>
    </message>
    <message>
        <source>%1 foot: %2 / foot length is %3, above the adult range (at most %4): check the mesh and the landmarks</source>
        <translation>piede %1: %2 / lunghezza del piede è %3, sopra l&apos;intervallo adulto (al massimo %4): controllare la mesh e i punti di repere</translation>
    </message>
    <message>
        <source>%1 foot: only %2 of %3 views registered (at least %4 must cover the foot): parts of the surface are guessed; capture again</source>
        <translation>piede %1: solo %2 di %3 viste registrate (almeno %4 devono coprire il piede): parti della superficie sono stimate; ripetere l&apos;acquisizione</translation>
    </message>
    <message>
        <source>%1 foot: view %2 fits the others with a residual of %3 mm (more than %4 mm): the foot may have moved or the calibration is off</source>
        <translation>piede %1: la vista %2 si adatta alle altre con un residuo di %3 mm (più di %4 mm): il piede potrebbe essersi mosso o la calibrazione è errata</translation>
    </message>
    <message>
        <source>%1 foot: the sole is missing (floor contact covers %2 % of length x width, at least %3 % expected): the girths round the sole are not reliable</source>
        <translation>piede %1: manca la pianta (il contatto con il suolo copre il %2 % di lunghezza x larghezza, almeno il %3 % atteso): le circonferenze attorno alla pianta non sono affidabili</translation>
    </message>
    <message>
        <source>The registration kept none of the %1 points of the %2 foot: the platform cut and the isolated-point filter removed them all. The cloud may be too sparse (see register.outlier_radius_mm and register.outlier_min_neighbours), below the platform or in other units (--units); check the cloud files.</source>
        <translation>La registrazione non ha mantenuto nessuno dei %1 punti del piede %2: il taglio della piattaforma e il filtro dei punti isolati li hanno rimossi tutti. La nuvola potrebbe essere troppo rada (vedere register.outlier_radius_mm e register.outlier_min_neighbours), sotto la piattaforma o in altre unità (--units); controllare i file delle nuvole.</translation>
    </message>
    <message>
        <source>%1 foot: only %2 of its %3 views registered: the foot may be seen from one side only and the other guessed; capture again</source>
        <translation>piede %1: solo %2 delle sue %3 viste registrate: il piede potrebbe essere visto da un solo lato e l&apos;altro stimato; ripetere l&apos;acquisizione</translation>
    </message>
</context>
<context>
    <name>Tissue</name>
    <message>
        <source>Granulation</source>
        <translation>Granulazione</translation>
    </message>
    <message>
        <source>Slough (fibrin)</source>
        <translation>Fibrina</translation>
    </message>
    <message>
        <source>Necrosis</source>
        <translation>Necrosi</translation>
    </message>
    <message>
        <source>Other (white)</source>
        <translation>Altro (bianco)</translation>
    </message>
</context>
<context>
    <name>Workflows</name>
    <message>
        <source>Foot scan</source>
        <translation>Scansione del piede</translation>
    </message>
    <message>
        <source>Scan both feet, review the mesh, landmarks and girths, export them.</source>
        <translation>Scansiona entrambi i piedi, controlla la mesh, i punti di repere e le circonferenze, quindi esportali.</translation>
    </message>
    <message>
        <source>Wound review</source>
        <translation>Valutazione della ferita</translation>
    </message>
    <message>
        <source>Review a skin ulcer in 3D and follow its area, depth and volume.</source>
        <translation>Esamina un&apos;ulcera cutanea in 3D e segui l&apos;evoluzione di area, profondità e volume.</translation>
    </message>
</context>
<context>
    <name>geometry</name>
    <message>
        <source>Register the %1 foot: only %2 of its %3 views fit (at least %4 needed; refused: %5). Check the clouds&apos; poses and units, raise max_pose_error_mm or max_pose_error_deg with register.global on, or lower register.min_views.</source>
        <translation>Registrazione del piede %1: solo %2 delle sue %3 viste si adattano (almeno %4 necessarie; rifiutate: %5). Controllare le pose e le unità delle nuvole, aumentare max_pose_error_mm o max_pose_error_deg con register.global attivo, oppure ridurre register.min_views.</translation>
    </message>
    <message>
        <source>left</source>
        <translation>sinistro</translation>
    </message>
    <message>
        <source>right</source>
        <translation>destro</translation>
    </message>
    <message>
        <source>none</source>
        <translation>nessuna</translation>
    </message>
    <message>
        <source>Smoothing the left foot (MLS)</source>
        <translation>Levigatura del piede sinistro (MLS)</translation>
    </message>
    <message>
        <source>Smoothing the right foot (MLS)</source>
        <translation>Levigatura del piede destro (MLS)</translation>
    </message>
</context>
<context>
    <name>pedis::acquisition::OpenNI2Source</name>
    <message>
        <source>OpenNI2 depth cameras (%1 connected)</source>
        <translation>Telecamere di profondità OpenNI2 (%1 collegate)</translation>
    </message>
</context>
<context>
    <name>pedis::acquisition::SequentialCapture</name>
    <message>
        <source>%1 sent no frame for %2 s; check its cable and power, then capture again</source>
        <translation>%1 non ha inviato immagini per %2 s; controllare cavo e alimentazione, poi ripetere l&apos;acquisizione</translation>
    </message>
    <message>
        <source>%1 disconnected during the capture; reconnect it and capture again</source>
        <translation>%1 si è scollegata durante l&apos;acquisizione; ricollegarla e ripetere</translation>
    </message>
</context>
<context>
    <name>pedis::acquisition::SessionPlaybackSource</name>
    <message>
        <source>Recorded session %1 (%2 frames per camera, looped)</source>
        <translation>Sessione registrata %1 (%2 fotogrammi per telecamera, in ciclo continuo)</translation>
    </message>
</context>
<context>
    <name>pedis::acquisition::ThreadedSource</name>
    <message>
        <source>%1: the device stopped responding (cable or power?); reconnect it and restart the previews</source>
        <translation>%1: il dispositivo non risponde più (cavo o alimentazione?); ricollegarlo e riavviare le anteprime</translation>
    </message>
</context>
<context>
    <name>pedis::app::AcquisitionController</name>
    <message>
        <source>&amp;Rig</source>
        <translation>&amp;Sistema</translation>
    </message>
    <message>
        <source>Simulated RGB-D rig (4 cameras)</source>
        <translation>Sistema RGB-D simulato (4 telecamere)</translation>
    </message>
    <message>
        <source>Simulated colour rig (5 cameras)</source>
        <translation>Sistema a colori simulato (5 telecamere)</translation>
    </message>
    <message>
        <source>OpenNI2 depth cameras (%1 connected)</source>
        <translation>Telecamere di profondità OpenNI2 (%1 collegate)</translation>
    </message>
    <message>
        <source>Webcams (%1 connected)</source>
        <translation>Webcam (%1 collegate)</translation>
    </message>
    <message>
        <source>Real devices: none built in</source>
        <translation>Dispositivi reali: nessuno incluso</translation>
    </message>
    <message>
        <source>Live &amp;previews</source>
        <translation>Ante&amp;prime dal vivo</translation>
    </message>
    <message>
        <source>&amp;Calibrate the rig...</source>
        <translation>&amp;Calibrare il sistema...</translation>
    </message>
    <message>
        <source>Capture the &amp;feet...</source>
        <translation>Acquisire i &amp;piedi...</translation>
    </message>
    <message>
        <source>No webcam is connected; plug one in and try again.</source>
        <translation>Nessuna webcam collegata; collegarne una e riprovare.</translation>
    </message>
    <message>
        <source>Live previews</source>
        <translation>Anteprime dal vivo</translation>
    </message>
    <message>
        <source>Folder of the new visit (%1)</source>
        <translation>Cartella della nuova visita (%1)</translation>
    </message>
    <message>
        <source>calibration</source>
        <translation>calibrazione</translation>
    </message>
    <message>
        <source>Calibration</source>
        <translation>Calibrazione</translation>
    </message>
    <message>
        <source>Capture</source>
        <translation>Acquisizione</translation>
    </message>
    <message>
        <source>Saved in %1</source>
        <translation>Salvato in %1</translation>
    </message>
    <message>
        <source>A webcam is calibrated on its own with Calibrate &gt; Wound camera (chessboard); the webcams have no rig calibration.</source>
        <translation>Una webcam si calibra da sola con Calibra &gt; Fotocamera delle ferite (scacchiera); le webcam non hanno una calibrazione del banco.</translation>
    </message>
    <message>
        <source>%1

Capture with this calibration anyway?</source>
        <translation>%1

Acquisire comunque con questa calibrazione?</translation>
    </message>
    <message>
        <source>No calibration saved for this rig: calibrate it (Ctrl+Shift+K) before capturing</source>
        <translation>Nessuna calibrazione salvata per questo sistema: calibratelo (Ctrl+Maiusc+K) prima di acquisire</translation>
    </message>
    <message>
        <source>Saved in %1, copied from %2</source>
        <translation>Salvata in %1, copiata da %2</translation>
    </message>
    <message>
        <source>This rig has no saved calibration. Calibrate it first (Workflow &gt; Calibrate the rig, Ctrl+Shift+K), then capture.</source>
        <translation>Questo sistema non ha una calibrazione salvata. Calibratelo prima (Flusso di lavoro &gt; Calibra il sistema, Ctrl+Maiusc+K), poi acquisite.</translation>
    </message>
    <message>
        <source>Calibrated from %1</source>
        <translation>Calibrata da %1</translation>
    </message>
    <message>
        <source>Wound camera calibration unreadable: %1</source>
        <translation>Calibrazione della fotocamera delle ferite illeggibile: %1</translation>
    </message>
    <message>
        <source>Wound camera: calibrated from this session&apos;s chessboard photos when the pipeline runs</source>
        <translation>Fotocamera delle ferite: calibrata dalle foto della scacchiera di questa sessione quando la pipeline viene eseguita</translation>
    </message>
    <message>
        <source>No wound camera calibration: calibrate it (Calibrate &gt; Wound camera) before importing photos</source>
        <translation>Nessuna calibrazione della fotocamera delle ferite: calibratela (Calibra &gt; Fotocamera delle ferite) prima di importare le foto</translation>
    </message>
    <message>
        <source>from this session&apos;s chessboard photos</source>
        <translation>dalle foto della scacchiera di questa sessione</translation>
    </message>
    <message>
        <source>Wound camera %1: chessboard calibration %2, RMS %3 px (%4 photos)</source>
        <translation>Fotocamera delle ferite %1: calibrazione con scacchiera %2, RMS %3 px (%4 foto)</translation>
    </message>
    <message>
        <source>Tower block calibration from this session&apos;s frames: mean residual %1 mm, %2 cameras</source>
        <translation>Calibrazione con blocco a torre dalle immagini di questa sessione: residuo medio %1 mm, %2 telecamere</translation>
    </message>
    <message>
        <source>Line-grid calibration from this session&apos;s images: RMS %1 px, %2 cameras</source>
        <translation>Calibrazione con modello a linee dalle immagini di questa sessione: RMS %1 px, %2 telecamere</translation>
    </message>
    <message>
        <source>%1
No calibration saved by the wizard; calibrate the rig (Ctrl+Shift+K) to reuse one</source>
        <translation>%1
Nessuna calibrazione salvata dalla procedura guidata; calibrate il sistema (Ctrl+Maiusc+K) per riutilizzarne una</translation>
    </message>
    <message>
        <source>New &amp;visit...</source>
        <translation>Nuova &amp;visita...</translation>
    </message>
    <message>
        <source>Capture the open visit %1 again? Its frames are kept aside in the visit&apos;s folder; the patient and visit stay the same.</source>
        <translation>Acquisire di nuovo la visita aperta %1? I suoi fotogrammi sono conservati a parte nella cartella della visita; il paziente e la visita restano gli stessi.</translation>
    </message>
    <message>
        <source>Capture again</source>
        <translation>Acquisisci di nuovo</translation>
    </message>
    <message>
        <source>New visit...</source>
        <translation>Nuova visita...</translation>
    </message>
    <message>
        <source>New visit</source>
        <translation>Nuova visita</translation>
    </message>
    <message>
        <source>Rig of this visit:</source>
        <translation>Sistema di questa visita:</translation>
    </message>
    <message>
        <source>Folder of the new visit (an empty one)</source>
        <translation>Cartella della nuova visita (una cartella vuota)</translation>
    </message>
    <message>
        <source>Unknown rig &apos;%1&apos;; choose one of: %2.</source>
        <translation>Sistema «%1» sconosciuto; scegliere tra: %2.</translation>
    </message>
    <message>
        <source>%1 already holds a visit; choose an empty folder for the new one (or open that visit and capture it again).</source>
        <translation>%1 contiene già una visita; scegliere una cartella vuota per la nuova (oppure aprire quella visita e acquisirla di nuovo).</translation>
    </message>
</context>
<context>
    <name>pedis::app::FootReviewController</name>
    <message>
        <source>left</source>
        <translation>sinistro</translation>
    </message>
    <message>
        <source>right</source>
        <translation>destro</translation>
    </message>
    <message>
        <source>Move %1 (%2 foot)</source>
        <translation>Sposta %1 (piede %2)</translation>
    </message>
    <message>
        <source>Set %1 (%2 foot)</source>
        <translation>Imposta %1 (piede %2)</translation>
    </message>
    <message>
        <source>Reset %1 to automatic (%2 foot)</source>
        <translation>Riporta %1 al valore automatico (piede %2)</translation>
    </message>
    <message>
        <source>%1 foot: the saved landmarks and values were not applied: %2</source>
        <translation>Piede %1: i punti e i valori salvati non sono stati applicati: %2</translation>
    </message>
    <message>
        <source>%1 on the %2 foot: measurements recomputed in %3 ms</source>
        <translation>%1 del piede %2: misure ricalcolate in %3 ms</translation>
    </message>
    <message>
        <source>%1 (%2 foot): %3
%4
Used by: %5
Drag to move it on the surface.</source>
        <translation>%1 (piede %2): %3
%4
Usato da: %5
Trascinalo per spostarlo sulla superficie.</translation>
    </message>
    <message>
        <source>Re-measuring the %1 foot...</source>
        <translation>Nuova misura del piede %1...</translation>
    </message>
    <message>
        <source>%1 foot re-measured.</source>
        <translation>Piede %1 misurato di nuovo.</translation>
    </message>
    <message>
        <source>Both feet</source>
        <translation>Entrambi i piedi</translation>
    </message>
    <message>
        <source>Left foot</source>
        <translation>Piede sinistro</translation>
    </message>
    <message>
        <source>Right foot</source>
        <translation>Piede destro</translation>
    </message>
</context>
<context>
    <name>pedis::app::MainWindow</name>
    <message>
        <source>Pedis</source>
        <translation>Pedis</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Annulla</translation>
    </message>
    <message>
        <source>Open a mesh or a session to begin.</source>
        <translation>Apri una mesh o una sessione per iniziare.</translation>
    </message>
    <message>
        <source>Stages</source>
        <translation>Fasi</translation>
    </message>
    <message>
        <source>Log</source>
        <translation>Registro</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;File</translation>
    </message>
    <message>
        <source>&amp;New session</source>
        <translation>&amp;Nuova sessione</translation>
    </message>
    <message>
        <source>New session</source>
        <translation>Nuova sessione</translation>
    </message>
    <message>
        <source>&amp;Open session...</source>
        <translation>&amp;Apri sessione...</translation>
    </message>
    <message>
        <source>Open &amp;mesh...</source>
        <translation>Apri &amp;mesh...</translation>
    </message>
    <message>
        <source>Open mesh</source>
        <translation>Apri mesh</translation>
    </message>
    <message>
        <source>Meshes (*.stl *.ply *.obj)</source>
        <translation>Mesh (*.stl *.ply *.obj)</translation>
    </message>
    <message>
        <source>Recent sessions</source>
        <translation>Sessioni recenti</translation>
    </message>
    <message>
        <source>&amp;Save session</source>
        <translation>&amp;Salva sessione</translation>
    </message>
    <message>
        <source>&amp;Report as PDF...</source>
        <translation>&amp;Rapporto in PDF...</translation>
    </message>
    <message>
        <source>&amp;Print report...</source>
        <translation>Stam&amp;pa rapporto...</translation>
    </message>
    <message>
        <source>Save session &amp;as...</source>
        <translation>Salva sessione &amp;con nome...</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Esci</translation>
    </message>
    <message>
        <source>&amp;Workflow</source>
        <translation>Flusso di &amp;lavoro</translation>
    </message>
    <message>
        <source>&amp;Pipeline</source>
        <translation>&amp;Elaborazione</translation>
    </message>
    <message>
        <source>&amp;Run</source>
        <translation>&amp;Esegui</translation>
    </message>
    <message>
        <source>&amp;Cancel</source>
        <translation>&amp;Annulla</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Visualizza</translation>
    </message>
    <message>
        <source>&amp;Reset camera</source>
        <translation>&amp;Reimposta la telecamera</translation>
    </message>
    <message>
        <source>&amp;Settings</source>
        <translation>&amp;Impostazioni</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Lingua</translation>
    </message>
    <message>
        <source>System default</source>
        <translation>Predefinita di sistema</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Aiuto</translation>
    </message>
    <message>
        <source>&amp;About Pedis</source>
        <translation>&amp;Informazioni su Pedis</translation>
    </message>
    <message>
        <source>Session options not applied: %1</source>
        <translation>Opzioni della sessione non applicate: %1</translation>
    </message>
    <message>
        <source>Pipeline finished.</source>
        <translation>Elaborazione completata.</translation>
    </message>
    <message>
        <source>Pipeline stopped: see the stage list.</source>
        <translation>Elaborazione interrotta: consulta l&apos;elenco delle fasi.</translation>
    </message>
    <message>
        <source>Running...</source>
        <translation>Esecuzione in corso...</translation>
    </message>
    <message>
        <source>Opening %1</source>
        <translation>Apertura di %1</translation>
    </message>
    <message>
        <source>About Pedis</source>
        <translation>Informazioni su Pedis</translation>
    </message>
    <message>
        <source>Language</source>
        <translation>Lingua</translation>
    </message>
    <message>
        <source>The language will change the next time Pedis starts.</source>
        <translation>La lingua cambierà al prossimo avvio di Pedis.</translation>
    </message>
    <message>
        <source>Change options of %1</source>
        <translation>Modifica le opzioni di %1</translation>
    </message>
    <message>
        <source>Stage options</source>
        <translation>Opzioni della fase</translation>
    </message>
    <message>
        <source>Measurements</source>
        <translation>Misure</translation>
    </message>
    <message>
        <source>&amp;Export</source>
        <translation>&amp;Esporta</translation>
    </message>
    <message>
        <source>Foot &amp;meshes...</source>
        <translation>&amp;Mesh dei piedi...</translation>
    </message>
    <message>
        <source>Export foot meshes (the file name is the folder; one file per foot)</source>
        <translation>Esporta le mesh dei piedi (il nome del file indica la cartella; un file per piede)</translation>
    </message>
    <message>
        <source>STL (*.stl);;PLY (*.ply);;OBJ (*.obj)</source>
        <translation>STL (*.stl);;PLY (*.ply);;OBJ (*.obj)</translation>
    </message>
    <message>
        <source>Measurements (CSV, JSON)...</source>
        <translation>Misure (CSV, JSON)...</translation>
    </message>
    <message>
        <source>Export measurements</source>
        <translation>Esporta le misure</translation>
    </message>
    <message>
        <source>CSV (*.csv);;JSON (*.json)</source>
        <translation>CSV (*.csv);;JSON (*.json)</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Modifica</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Annulla</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Ripeti</translation>
    </message>
    <message>
        <source>no stage</source>
        <translation>nessuna fase</translation>
    </message>
    <message>
        <source>Options of %1 changed; re-running from there.</source>
        <translation>Opzioni di %1 modificate; nuova esecuzione da questa fase.</translation>
    </message>
    <message>
        <source>Export meshes</source>
        <translation>Esporta le mesh</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a mesh format; choose stl, ply or obj.</source>
        <translation>&apos;%1&apos; non è un formato di mesh; scegli stl, ply o obj.</translation>
    </message>
    <message>
        <source>No foot has been measured yet: run the pipeline first.</source>
        <translation>Nessun piede è stato ancora misurato: esegui prima la pipeline.</translation>
    </message>
    <message>
        <source>Replace files?</source>
        <translation>Sostituire i file?</translation>
    </message>
    <message>
        <source>These files exist:
%1

Replace them?</source>
        <translation>Questi file esistono:
%1

Sostituirli?</translation>
    </message>
    <message>
        <source>cannot create the folder %1; check the path and your rights</source>
        <translation>impossibile creare la cartella %1; controlla il percorso e i permessi</translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation>Esportato: %1</translation>
    </message>
    <message>
        <source>Choose a file ending in .csv or .json.</source>
        <translation>Scegli un file che termina con .csv o .json.</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Pedis %1&lt;/h3&gt;&lt;p&gt;Foot scanning and skin-ulcer review workstation.&lt;/p&gt;&lt;p&gt;Built with Qt %2, VTK %3, PCL %4, OpenCV %5 and Eigen %6.&lt;/p&gt;&lt;p&gt;The default wound segmentation is learned from the Foot Ulcer Segmentation Challenge data (Wang et al., FUSeg, MICCAI 2021), licensed CC BY-NC 4.0: non-commercial use.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Pedis %1&lt;/h3&gt;&lt;p&gt;Postazione per la scansione del piede e il monitoraggio delle ulcere cutanee.&lt;/p&gt;&lt;p&gt;Realizzato con Qt %2, VTK %3, PCL %4, OpenCV %5 ed Eigen %6.&lt;/p&gt;&lt;p&gt;La segmentazione predefinita delle ferite è appresa dai dati del Foot Ulcer Segmentation Challenge (Wang et al., FUSeg, MICCAI 2021), con licenza CC BY-NC 4.0: uso non commerciale.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Records</source>
        <translation>Cartelle</translation>
    </message>
    <message>
        <source>&amp;Preferences...</source>
        <translation>&amp;Preferenze...</translation>
    </message>
    <message>
        <source>Records: %1</source>
        <translation>Cartelle: %1</translation>
    </message>
    <message>
        <source>Wound photo</source>
        <translation>Foto della ferita</translation>
    </message>
    <message>
        <source>Wound measurements</source>
        <translation>Misure della ferita</translation>
    </message>
    <message>
        <source>&amp;Import wound photos...</source>
        <translation>&amp;Importa foto della ferita...</translation>
    </message>
    <message>
        <source>Import wound photos</source>
        <translation>Importa foto della ferita</translation>
    </message>
    <message>
        <source>Wound session created in %1</source>
        <translation>Sessione della ferita creata in %1</translation>
    </message>
    <message>
        <source>&amp;Calibrate</source>
        <translation>&amp;Calibra</translation>
    </message>
    <message>
        <source>&amp;Wound camera (chessboard)...</source>
        <translation>Fotocamera delle &amp;ferite (scacchiera)...</translation>
    </message>
    <message>
        <source>Wound camera calibrated: %1 (File &gt; Import wound photos uses it)</source>
        <translation>Fotocamera delle ferite calibrata: %1 (File &gt; Importa foto della ferita la usa)</translation>
    </message>
    <message>
        <source>Segmentation</source>
        <translation>Segmentazione</translation>
    </message>
    <message>
        <source>HSI silhouettes on the blue background (line-grid document §2.3): the foot as seen, background darkened, outline in yellow.</source>
        <translation>Silhouette HSI sullo sfondo blu (documento della griglia di linee, §2.3): il piede come è visto, sfondo scurito, contorno in giallo.</translation>
    </message>
    <message>
        <source>%1 % removed, %2 % outside the band-pass</source>
        <translation>%1 % rimossi, %2 % fuori dal passa-banda</translation>
    </message>
    <message>
        <source>IR masks (RGB-D document §4.2: Otsu threshold of the IR image, opening; the mask selects the depth pixels). %1 removed by the mask (reflections), %2 kept but outside the band-pass; grey: the IR image.</source>
        <translation>Maschere IR (documento RGB-D §4.2: soglia di Otsu dell&apos;immagine IR, apertura; la maschera seleziona i pixel di profondità). %1 rimossi dalla maschera (riflessi), %2 mantenuti ma fuori dal passa-banda; grigio: l&apos;immagine IR.</translation>
    </message>
    <message>
        <source>3D &amp;items</source>
        <translation>&amp;Elementi 3D</translation>
    </message>
    <message>
        <source>3D items</source>
        <translation>Elementi 3D</translation>
    </message>
    <message>
        <source>Camera clouds</source>
        <translation>Nuvole delle telecamere</translation>
    </message>
    <message>
        <source>Each camera&apos;s cloud, one colour per camera</source>
        <translation>La nuvola di ogni telecamera, un colore per telecamera</translation>
    </message>
    <message>
        <source>Fused clouds</source>
        <translation>Nuvole fuse</translation>
    </message>
    <message>
        <source>Each foot&apos;s registered (fused) cloud</source>
        <translation>La nuvola registrata (fusa) di ogni piede</translation>
    </message>
    <message>
        <source>Meshes</source>
        <translation>Mesh</translation>
    </message>
    <message>
        <source>Each foot&apos;s mesh with its girths and landmarks</source>
        <translation>La mesh di ogni piede con le sue circonferenze e i suoi punti di repere</translation>
    </message>
    <message>
        <source>Left foot</source>
        <translation>Piede sinistro</translation>
    </message>
    <message>
        <source>Everything of the left foot</source>
        <translation>Tutto il piede sinistro</translation>
    </message>
    <message>
        <source>Right foot</source>
        <translation>Piede destro</translation>
    </message>
    <message>
        <source>Everything of the right foot</source>
        <translation>Tutto il piede destro</translation>
    </message>
    <message>
        <source>Stop the running stages (Esc); finished results are kept</source>
        <translation>Interrompe le fasi in corso (Esc); i risultati già ottenuti sono conservati</translation>
    </message>
    <message>
        <source>%1 - Pedis</source>
        <translation>%1 - Pedis</translation>
    </message>
    <message>
        <source>Save the changes before opening another session?</source>
        <translation>Salvare le modifiche prima di aprire un&apos;altra sessione?</translation>
    </message>
    <message>
        <source>The session was saved before attaching it: the records keep the values on screen.</source>
        <translation>La sessione è stata salvata prima di essere allegata: le cartelle cliniche conservano i valori sullo schermo.</translation>
    </message>
    <message>
        <source>Save the changes before starting a new session?</source>
        <translation>Salvare le modifiche prima di iniziare una nuova sessione?</translation>
    </message>
    <message>
        <source>Open session folder</source>
        <translation>Apri cartella della sessione</translation>
    </message>
    <message>
        <source>Save the changes before opening a mesh?</source>
        <translation>Salvare le modifiche prima di aprire una mesh?</translation>
    </message>
    <message>
        <source>Save the changes before switching to another workflow?</source>
        <translation>Salvare le modifiche prima di passare a un altro flusso di lavoro?</translation>
    </message>
    <message>
        <source>Save the changes before opening the new capture?</source>
        <translation>Salvare le modifiche prima di aprire la nuova acquisizione?</translation>
    </message>
    <message>
        <source>(the values on screen, with their unsaved changes)</source>
        <translation>(i valori sullo schermo, con le loro modifiche non salvate)</translation>
    </message>
    <message>
        <source>Save the changes before opening the new wound session?</source>
        <translation>Salvare le modifiche prima di aprire la nuova sessione della lesione?</translation>
    </message>
    <message>
        <source>A pipeline is running. Save the changes before quitting? The run is stopped.</source>
        <translation>È in corso una pipeline. Salvare le modifiche prima di uscire? L&apos;elaborazione viene interrotta.</translation>
    </message>
    <message>
        <source>Save the changes before quitting?</source>
        <translation>Salvare le modifiche prima di uscire?</translation>
    </message>
</context>
<context>
    <name>pedis::app::PreferencesDialog</name>
    <message>
        <source>Preferences</source>
        <translation>Preferenze</translation>
    </message>
    <message>
        <source>Records database</source>
        <translation>Database delle cartelle</translation>
    </message>
    <message>
        <source>SQLite file on this workstation</source>
        <translation>File SQLite su questa postazione</translation>
    </message>
    <message>
        <source>PostgreSQL database shared by the clinic</source>
        <translation>Database PostgreSQL condiviso dalla clinica</translation>
    </message>
    <message>
        <source>Browse...</source>
        <translation>Sfoglia...</translation>
    </message>
    <message>
        <source>Not saved: used until Pedis quits. To connect at start-up, put it in ~/.pgpass (mode 0600) or in the environment variable PEDIS_PG_PASSWORD.</source>
        <translation>Non salvata: usata finché Pedis resta aperto. Per connettersi all&apos;avvio, inserirla in ~/.pgpass (modo 0600) o nella variabile d&apos;ambiente PEDIS_PG_PASSWORD.</translation>
    </message>
    <message>
        <source>Test connection</source>
        <translation>Verifica connessione</translation>
    </message>
    <message>
        <source>File</source>
        <translation>File</translation>
    </message>
    <message>
        <source>Host</source>
        <translation>Host</translation>
    </message>
    <message>
        <source>Port</source>
        <translation>Porta</translation>
    </message>
    <message>
        <source>Database</source>
        <translation>Database</translation>
    </message>
    <message>
        <source>User</source>
        <translation>Utente</translation>
    </message>
    <message>
        <source>Password</source>
        <translation>Password</translation>
    </message>
    <message>
        <source>General</source>
        <translation>Generale</translation>
    </message>
    <message>
        <source>System default</source>
        <translation>Predefinita di sistema</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>off</source>
        <translation>disattivato</translation>
    </message>
    <message>
        <source>Language (at the next start)</source>
        <translation>Lingua (al prossimo avvio)</translation>
    </message>
    <message>
        <source>Autosave the open session after</source>
        <translation>Salva automaticamente la sessione aperta dopo</translation>
    </message>
    <message>
        <source>Records database file</source>
        <translation>File del database delle cartelle</translation>
    </message>
    <message>
        <source>SQLite (*.sqlite *.db)</source>
        <translation>SQLite (*.sqlite *.db)</translation>
    </message>
    <message>
        <source>Give the PostgreSQL server&apos;s host name or address.</source>
        <translation>Indicare il nome host o l&apos;indirizzo del server PostgreSQL.</translation>
    </message>
    <message>
        <source>Give the name of the clinic&apos;s database.</source>
        <translation>Indicare il nome del database della clinica.</translation>
    </message>
    <message>
        <source>Connecting...</source>
        <translation>Connessione...</translation>
    </message>
    <message>
        <source>Connected to %1 (records schema version %2).</source>
        <translation>Connesso a %1 (versione dello schema delle cartelle %2).</translation>
    </message>
    <message>
        <source>Cannot connect: %1</source>
        <translation>Connessione impossibile: %1</translation>
    </message>
    <message>
        <source>After each edit of the open session, its autosave is written this long after it (1 s, the default: half a second after it), so that a crash loses no edit. Off: only Save keeps the edits.</source>
        <translation>Dopo ogni modifica della sessione aperta, il suo salvataggio automatico viene scritto dopo questo intervallo (1 s, il valore predefinito: mezzo secondo dopo), così che un arresto anomalo non perda alcuna modifica. Disattivato: solo Salva conserva le modifiche.</translation>
    </message>
</context>
<context>
    <name>pedis::app::RecordsPage</name>
    <message>
        <source>Search patients</source>
        <translation>Cerca pazienti</translation>
    </message>
    <message>
        <source>Add patient...</source>
        <translation>Aggiungi paziente...</translation>
    </message>
    <message>
        <source>Visit, scan or note</source>
        <translation>Visita, scansione o nota</translation>
    </message>
    <message>
        <source>Details</source>
        <translation>Dettagli</translation>
    </message>
    <message>
        <source>Add visit...</source>
        <translation>Aggiungi visita...</translation>
    </message>
    <message>
        <source>Add note...</source>
        <translation>Aggiungi nota...</translation>
    </message>
    <message>
        <source>Attach open session</source>
        <translation>Allega la sessione aperta</translation>
    </message>
    <message>
        <source>Records the session open in the main window, with its measurements, as a scan of the selected visit.</source>
        <translation>Registra la sessione aperta nella finestra principale, con le sue misure, come scansione della visita selezionata.</translation>
    </message>
    <message>
        <source>Open scan&apos;s session</source>
        <translation>Apri la sessione della scansione</translation>
    </message>
    <message>
        <source>Wound area</source>
        <translation>Area della ferita</translation>
    </message>
    <message>
        <source>Wound depth</source>
        <translation>Profondità della ferita</translation>
    </message>
    <message>
        <source>Wound volume</source>
        <translation>Volume della ferita</translation>
    </message>
    <message>
        <source>Visit A</source>
        <translation>Visita A</translation>
    </message>
    <message>
        <source>Visit B</source>
        <translation>Visita B</translation>
    </message>
    <message>
        <source>Foot measurements</source>
        <translation>Misure del piede</translation>
    </message>
    <message>
        <source>Compare visits</source>
        <translation>Confronta visite</translation>
    </message>
    <message>
        <source>Records: not connected.</source>
        <translation>Cartelle: non connesso.</translation>
    </message>
    <message>
        <source>Records: cannot connect: %1</source>
        <translation>Cartelle: connessione impossibile: %1</translation>
    </message>
    <message>
        <source>Records: %1</source>
        <translation>Cartelle: %1</translation>
    </message>
    <message>
        <source>Records database: %1</source>
        <translation>Database delle cartelle: %1</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Add patient</source>
        <translation>Aggiungi paziente</translation>
    </message>
    <message>
        <source>connect to a records database first (Settings &gt; Preferences)</source>
        <translation>connettersi prima a un database delle cartelle (Impostazioni &gt; Preferenze)</translation>
    </message>
    <message>
        <source>give the patient&apos;s identifier and family name</source>
        <translation>indicare l&apos;identificativo e il cognome del paziente</translation>
    </message>
    <message>
        <source>Patient added.</source>
        <translation>Paziente aggiunto.</translation>
    </message>
    <message>
        <source>Add visit</source>
        <translation>Aggiungi visita</translation>
    </message>
    <message>
        <source>select a patient first</source>
        <translation>selezionare prima un paziente</translation>
    </message>
    <message>
        <source>choose the visit&apos;s date</source>
        <translation>scegliere la data della visita</translation>
    </message>
    <message>
        <source>Visit %1 added.</source>
        <translation>Visita %1 aggiunta.</translation>
    </message>
    <message>
        <source>Add note</source>
        <translation>Aggiungi nota</translation>
    </message>
    <message>
        <source>the note is empty</source>
        <translation>la nota è vuota</translation>
    </message>
    <message>
        <source>Note added.</source>
        <translation>Nota aggiunta.</translation>
    </message>
    <message>
        <source>Attach session</source>
        <translation>Allega sessione</translation>
    </message>
    <message>
        <source>open or save a session first</source>
        <translation>aprire o salvare prima una sessione</translation>
    </message>
    <message>
        <source>select the visit the session belongs to</source>
        <translation>selezionare la visita a cui appartiene la sessione</translation>
    </message>
    <message>
        <source>Session attached to the visit.</source>
        <translation>Sessione allegata alla visita.</translation>
    </message>
    <message>
        <source>Records</source>
        <translation>Cartelle</translation>
    </message>
    <message>
        <source>Visit %1</source>
        <translation>Visita %1</translation>
    </message>
    <message>
        <source>Wound scan</source>
        <translation>Scansione della ferita</translation>
    </message>
    <message>
        <source>Foot scan</source>
        <translation>Scansione del piede</translation>
    </message>
    <message numerus="yes">
        <source>%n measurement(s); double-click to open the session</source>
        <translation>
            <numerusform>%n misura; doppio clic per aprire la sessione</numerusform>
            <numerusform>%n misure; doppio clic per aprire la sessione</numerusform>
        </translation>
    </message>
    <message>
        <source>Note</source>
        <translation>Nota</translation>
    </message>
    <message>
        <source>Visit %1 (%2)</source>
        <translation>Visita %1 (%2)</translation>
    </message>
    <message>
        <source>Follow-up</source>
        <translation>Follow-up</translation>
    </message>
    <message>
        <source>Visit</source>
        <translation>Visita</translation>
    </message>
    <message>
        <source>Date</source>
        <translation>Data</translation>
    </message>
    <message>
        <source>Day</source>
        <translation>Giorno</translation>
    </message>
    <message>
        <source>Value [%1]</source>
        <translation>Valore [%1]</translation>
    </message>
    <message>
        <source>From previous [%]</source>
        <translation>Dalla precedente [%]</translation>
    </message>
    <message>
        <source>From first [%]</source>
        <translation>Dalla prima [%]</translation>
    </message>
    <message>
        <source>Measurement</source>
        <translation>Misura</translation>
    </message>
    <message>
        <source>Side</source>
        <translation>Lato</translation>
    </message>
    <message>
        <source>Visit %1
%2</source>
        <translation>Visita %1
%2</translation>
    </message>
    <message>
        <source>Change, last from first [%]</source>
        <translation>Variazione, ultima rispetto alla prima [%]</translation>
    </message>
    <message>
        <source>left</source>
        <translation>sinistro</translation>
    </message>
    <message>
        <source>right</source>
        <translation>destro</translation>
    </message>
    <message>
        <source>Kind</source>
        <translation>Tipo</translation>
    </message>
    <message>
        <source>Difference B - A</source>
        <translation>Differenza B - A</translation>
    </message>
    <message>
        <source>Change [%]</source>
        <translation>Variazione [%]</translation>
    </message>
    <message>
        <source>Open session</source>
        <translation>Apri sessione</translation>
    </message>
    <message>
        <source>the session folder %1 is not there any more; was it moved to another disk?</source>
        <translation>la cartella della sessione %1 non c&apos;è più; è stata spostata su un altro disco?</translation>
    </message>
    <message>
        <source>YYYY-MM-DD</source>
        <translation>AAAA-MM-GG</translation>
    </message>
    <message>
        <source>Identifier (MRN)</source>
        <translation>Identificativo (MRN)</translation>
    </message>
    <message>
        <source>Family name</source>
        <translation>Cognome</translation>
    </message>
    <message>
        <source>Given name</source>
        <translation>Nome</translation>
    </message>
    <message>
        <source>Birth date</source>
        <translation>Data di nascita</translation>
    </message>
    <message>
        <source>Sex</source>
        <translation>Sesso</translation>
    </message>
    <message>
        <source>Date of the visit</source>
        <translation>Data della visita</translation>
    </message>
    <message>
        <source>Note about the patient:</source>
        <translation>Nota sul paziente:</translation>
    </message>
    <message>
        <source>Note about the selected visit:</source>
        <translation>Nota sulla visita selezionata:</translation>
    </message>
    <message>
        <source>Anatomical site (optional, e.g. left heel):</source>
        <translation>Sede anatomica (facoltativa, ad es. tallone sinistro):</translation>
    </message>
    <message>
        <source>Left foot: %1</source>
        <translation>Piede sinistro: %1</translation>
    </message>
    <message>
        <source>Right foot: %1</source>
        <translation>Piede destro: %1</translation>
    </message>
    <message>
        <source>Records: connecting to %1...</source>
        <translation>Cartelle: connessione a %1...</translation>
    </message>
    <message>
        <source>the session was not saved; save it to attach the values on screen</source>
        <translation>la sessione non è stata salvata; salvarla per allegare i valori sullo schermo</translation>
    </message>
    <message>
        <source>the session has no measurements yet: run its pipeline (Pipeline &gt; Run) and save the session, then attach it</source>
        <translation>la sessione non ha ancora misure: eseguire la sua pipeline (Pipeline &gt; Esegui) e salvare la sessione, poi allegarla</translation>
    </message>
</context>
<context>
    <name>pedis::app::ReportController</name>
    <message>
        <source>The report has no follow-up plot: %1</source>
        <translation>Il referto non ha il grafico di follow-up: %1</translation>
    </message>
    <message>
        <source>Report printed to %1</source>
        <translation>Referto stampato in %1</translation>
    </message>
    <message>
        <source>Report sent to the printer %1</source>
        <translation>Rapporto inviato alla stampante %1</translation>
    </message>
    <message>
        <source>Report as PDF</source>
        <translation>Rapporto in PDF</translation>
    </message>
    <message>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
    <message>
        <source>Report</source>
        <translation>Rapporto</translation>
    </message>
    <message>
        <source>Report written to %1</source>
        <translation>Rapporto scritto in %1</translation>
    </message>
    <message>
        <source>Print report</source>
        <translation>Stampa rapporto</translation>
    </message>
    <message>
        <source>(the review on screen; it is not saved as a session)</source>
        <translation>(la revisione sullo schermo; non è salvata come sessione)</translation>
    </message>
    <message>
        <source>(the review on screen, with its unsaved changes; the session&apos;s files are unchanged until you save)</source>
        <translation>(la revisione sullo schermo, con le modifiche non salvate; i file della sessione restano invariati finché non si salva)</translation>
    </message>
    <message>
        <source>Nothing to report yet: open a session or a mesh and run its pipeline (Pipeline &gt; Run).</source>
        <translation>Ancora nulla da riportare: aprire una sessione o una mesh ed eseguirne la pipeline (Pipeline &gt; Esegui).</translation>
    </message>
    <message>
        <source>The session has no results yet: run its pipeline (Pipeline &gt; Run), then make the report.</source>
        <translation>La sessione non ha ancora risultati: eseguirne la pipeline (Pipeline &gt; Esegui), poi creare il rapporto.</translation>
    </message>
</context>
<context>
    <name>pedis::app::SessionController</name>
    <message>
        <source>Autosave failed: %1</source>
        <translation>Salvataggio automatico non riuscito: %1</translation>
    </message>
    <message>
        <source>Recover unsaved changes?</source>
        <translation>Recuperare le modifiche non salvate?</translation>
    </message>
    <message>
        <source>Pedis found changes autosaved at %1 (UTC) that were never saved, to %2.

Recover them? The saved session stays as it is until you save.</source>
        <translation>Pedis ha trovato modifiche salvate automaticamente alle %1 (UTC) e mai salvate, per %2.

Recuperarle? La sessione salvata resta invariata finché non si salva.</translation>
    </message>
    <message>
        <source>a session never saved</source>
        <translation>una sessione mai salvata</translation>
    </message>
    <message>
        <source>the session in %1</source>
        <translation>la sessione in %1</translation>
    </message>
    <message>
        <source>Recover</source>
        <translation>Recupera</translation>
    </message>
    <message>
        <source>Discard</source>
        <translation>Scarta</translation>
    </message>
    <message>
        <source>Later</source>
        <translation>Più tardi</translation>
    </message>
    <message>
        <source>An autosave was not read: %1</source>
        <translation>Un salvataggio automatico non è stato letto: %1</translation>
    </message>
    <message>
        <source>Recovered an autosaved session that was never saved; save it to keep it.</source>
        <translation>Recuperata una sessione mai salvata dal salvataggio automatico; salvarla per conservarla.</translation>
    </message>
    <message>
        <source>Open session</source>
        <translation>Apri sessione</translation>
    </message>
    <message>
        <source>Recovered the autosaved changes; save the session to keep them.</source>
        <translation>Modifiche salvate automaticamente recuperate; salvare la sessione per conservarle.</translation>
    </message>
    <message>
        <source>Opened session %1</source>
        <translation>Sessione %1 aperta</translation>
    </message>
    <message>
        <source>Save session</source>
        <translation>Salva sessione</translation>
    </message>
    <message>
        <source>Replace session?</source>
        <translation>Sostituire la sessione?</translation>
    </message>
    <message>
        <source>%1

Replace the session in this folder? This cannot be undone.</source>
        <translation>%1

Sostituire la sessione in questa cartella? L&apos;operazione non può essere annullata.</translation>
    </message>
    <message>
        <source>Saved session %1</source>
        <translation>Sessione %1 salvata</translation>
    </message>
    <message>
        <source>Open session folder</source>
        <translation>Apri cartella della sessione</translation>
    </message>
    <message>
        <source>Save session in folder</source>
        <translation>Salva sessione nella cartella</translation>
    </message>
    <message>
        <source>The saved landmarks were not read: %1</source>
        <translation>I punti di repere salvati non sono stati letti: %1</translation>
    </message>
    <message>
        <source>Save changes?</source>
        <translation>Salvare le modifiche?</translation>
    </message>
    <message>
        <source>The session in %1 has changes that are not saved. Discard loses them.</source>
        <translation>La sessione in %1 ha modifiche non salvate. Scartare le perde.</translation>
    </message>
    <message>
        <source>The review on screen was never saved. Discard loses it.</source>
        <translation>La revisione sullo schermo non è mai stata salvata. Scartare la perde.</translation>
    </message>
    <message>
        <source>Unsaved changes discarded.</source>
        <translation>Modifiche non salvate scartate.</translation>
    </message>
</context>
<context>
    <name>pedis::app::WebcamSource</name>
    <message>
        <source>Webcams through Qt Multimedia (%1 connected)</source>
        <translation>Webcam tramite Qt Multimedia (%1 collegate)</translation>
    </message>
    <message>
        <source>%1 is no longer connected; plug it in and restart the previews</source>
        <translation>%1 non è più collegata; collegarla e riavviare le anteprime</translation>
    </message>
    <message>
        <source>%1 was unplugged</source>
        <translation>%1 è stata scollegata</translation>
    </message>
</context>
<context>
    <name>pedis::app::WoundReviewController</name>
    <message>
        <source>Wound outline: %1</source>
        <translation>Contorno della ferita: %1</translation>
    </message>
    <message>
        <source>Exudate score %1</source>
        <translation>Punteggio dell&apos;essudato %1</translation>
    </message>
    <message>
        <source>The edited wound outline %1 named in wound.json is missing; the automatic outline is shown.</source>
        <translation>Il contorno modificato %1 indicato in wound.json manca; è mostrato il contorno automatico.</translation>
    </message>
    <message>
        <source>Wound review unavailable: %1</source>
        <translation>Esame della ferita non disponibile: %1</translation>
    </message>
    <message>
        <source>The edited wound outline %1 is not of photo 1&apos;s size; the automatic outline is shown.</source>
        <translation>Il contorno modificato %1 non ha la dimensione della foto 1; è mostrato il contorno automatico.</translation>
    </message>
    <message>
        <source>Measuring the outline...</source>
        <translation>Misura del contorno...</translation>
    </message>
    <message>
        <source>The wound outline could not be measured: %1</source>
        <translation>Non è stato possibile misurare il contorno della ferita: %1</translation>
    </message>
    <message>
        <source>Cannot measure this outline: %1</source>
        <translation>Impossibile misurare questo contorno: %1</translation>
    </message>
    <message>
        <source>Run the wound pipeline to review a wound.</source>
        <translation>Esegui la pipeline della ferita per esaminare una ferita.</translation>
    </message>
    <message>
        <source>Length × width</source>
        <translation>Lunghezza × larghezza</translation>
    </message>
    <message>
        <source>Wound length by wound width (see each one&apos;s definition).</source>
        <translation>Lunghezza della ferita per la sua larghezza (vedi la definizione di ciascuna).</translation>
    </message>
    <message>
        <source>Length / width</source>
        <translation>Lunghezza / larghezza</translation>
    </message>
    <message>
        <source>Ratio of the wound length to its width (no unit: relative shape).</source>
        <translation>Rapporto tra la lunghezza della ferita e la sua larghezza (senza unità: forma relativa).</translation>
    </message>
    <message>
        <source>Depth / length</source>
        <translation>Profondità / lunghezza</translation>
    </message>
    <message>
        <source>Ratio of the deepest point&apos;s depth to the wound length (no unit).</source>
        <translation>Rapporto tra la profondità del punto più profondo e la lunghezza della ferita (senza unità).</translation>
    </message>
    <message>
        <source>Share of the wound&apos;s pixels in photo 1 classified by colour (red granulation, yellow slough, black necrosis, white infection or maceration).</source>
        <translation>Quota dei pixel della ferita nella foto 1 classificati per colore (rosso granulazione, giallo fibrina, nero necrosi, bianco infezione o macerazione).</translation>
    </message>
    <message>
        <source>WBP tissue score</source>
        <translation>Punteggio tessutale WBP</translation>
    </message>
    <message>
        <source>Wound Bed Preparation tissue score: A 100 % granulation; B 50-100 % granulation with fibrin; C below 50 % granulation with fibrin; D necrosis present.</source>
        <translation>Punteggio tessutale della preparazione del letto della ferita: A 100 % granulazione; B 50-100 % granulazione con fibrina; C meno del 50 % granulazione con fibrina; D necrosi presente.</translation>
    </message>
    <message>
        <source>Exudate score</source>
        <translation>Punteggio dell&apos;essudato</translation>
    </message>
    <message>
        <source>not assessed</source>
        <translation>non valutato</translation>
    </message>
    <message>
        <source>Entered by the clinician: 1 under control, 2 partially controlled, 3 out of control.</source>
        <translation>Inserito dal clinico: 1 sotto controllo, 2 parzialmente controllato, 3 fuori controllo.</translation>
    </message>
    <message>
        <source>Outline %1; measured in %2 s.</source>
        <translation>Contorno %1; misurato in %2 s.</translation>
    </message>
    <message>
        <source>edited</source>
        <translation>modificato</translation>
    </message>
    <message>
        <source>automatic</source>
        <translation>automatico</translation>
    </message>
    <message>
        <source>Automatic measurements; measuring the outline...</source>
        <translation>Misure automatiche; misura del contorno...</translation>
    </message>
    <message>
        <source>Depth below skin (mm)</source>
        <translation>Profondità sotto la cute (mm)</translation>
    </message>
    <message>
        <source>Depth (relative)</source>
        <translation>Profondità (relativa)</translation>
    </message>
    <message>
        <source>cannot create %1; check that you may write there</source>
        <translation>impossibile creare %1; verifica di poter scrivere lì</translation>
    </message>
    <message>
        <source>wound.json was not written: the current outline is not measured (%1).</source>
        <translation>wound.json non è stato scritto: il contorno attuale non è misurato (%1).</translation>
    </message>
    <message>
        <source>still measuring</source>
        <translation>misura in corso</translation>
    </message>
    <message>
        <source>The autosaved wound outline could not be read; the saved outline is shown.</source>
        <translation>Il contorno della ferita salvato automaticamente non è leggibile; viene mostrato il contorno salvato.</translation>
    </message>
    <message>
        <source>(autosaved)</source>
        <translation>(salvataggio automatico)</translation>
    </message>
    <message>
        <source>The depth colours could not be drawn: %1</source>
        <translation>Non è stato possibile disegnare i colori della profondità: %1</translation>
    </message>
    <message>
        <source>The saved wound review was not read: %1</source>
        <translation>La revisione della ferita salvata non è stata letta: %1</translation>
    </message>
</context>
<context>
    <name>pedis::calibration::CalibrationRun</name>
    <message>
        <source>no line-grid pattern description was given</source>
        <translation>non è stata fornita alcuna descrizione del modello a linee</translation>
    </message>
    <message>
        <source>The calibration is still running; wait for it to finish.</source>
        <translation>La calibrazione è in corso; attendere che finisca.</translation>
    </message>
    <message>
        <source>%1 is not calibrated; retry this camera before saving.</source>
        <translation>%1 non è calibrata; ripetere questa telecamera prima di salvare.</translation>
    </message>
    <message>
        <source>cannot create the folder %1; check the path and your rights</source>
        <translation>impossibile creare la cartella %1; verificare il percorso e i permessi</translation>
    </message>
</context>
<context>
    <name>pedis::core::Pipeline</name>
    <message>
        <source>options changed; needs to run again</source>
        <translation>opzioni modificate; è necessario eseguire di nuovo</translation>
    </message>
    <message>
        <source>not run: input stage &apos;%1&apos; did not finish</source>
        <translation>non eseguita: la fase di ingresso «%1» non è stata completata</translation>
    </message>
    <message>
        <source>%1 failed: %2</source>
        <translation>%1 non riuscita: %2</translation>
    </message>
    <message>
        <source>waiting for a worker</source>
        <translation>in attesa di un thread di lavoro</translation>
    </message>
    <message>
        <source>running</source>
        <translation>in esecuzione</translation>
    </message>
    <message>
        <source>done</source>
        <translation>completata</translation>
    </message>
    <message>
        <source>%1 done in %2 s%3</source>
        <translation>%1 completata in %2 s%3</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>annullata</translation>
    </message>
    <message>
        <source>%1 cancelled</source>
        <translation>%1 annullata</translation>
    </message>
</context>
<context>
    <name>pedis::core::PipelineModel</name>
    <message>
        <source>idle</source>
        <translation>inattiva</translation>
    </message>
    <message>
        <source>queued</source>
        <translation>in coda</translation>
    </message>
    <message>
        <source>running</source>
        <translation>in esecuzione</translation>
    </message>
    <message>
        <source>done</source>
        <translation>completata</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>non riuscita</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>annullata</translation>
    </message>
    <message>
        <source>Stage</source>
        <translation>Fase</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Stato</translation>
    </message>
    <message>
        <source>Progress (%)</source>
        <translation>Avanzamento (%)</translation>
    </message>
    <message>
        <source>Time (s)</source>
        <translation>Durata (s)</translation>
    </message>
    <message>
        <source>Message</source>
        <translation>Messaggio</translation>
    </message>
</context>
<context>
    <name>pedis::measurement</name>
    <message>
        <source>Foot measurement: the mesh is empty (no triangles), so there is no foot to measure. Load or reconstruct a foot mesh first.</source>
        <translation>Misura del piede: la mesh è vuota (nessun triangolo), quindi non c&apos;è alcun piede da misurare. Carica o ricostruisci prima una mesh del piede.</translation>
    </message>
    <message>
        <source>Foot measurement: the mesh is in the &apos;%1&apos; frame, but feet are measured in the world frame of the rig (mm, Y up, Z heel to toe, sole on y = 0). Transform the mesh into the world frame first.</source>
        <translation>Misura del piede: la mesh è nel sistema di riferimento «%1», ma i piedi vengono misurati nel sistema di riferimento mondo del dispositivo (mm, Y verso l&apos;alto, Z dal tallone alle dita, pianta su y = 0). Trasforma prima la mesh nel sistema di riferimento mondo.</translation>
    </message>
    <message>
        <source>Foot measurement: triangle %1 refers to vertex %2, but the mesh has %3 vertices. The mesh file is corrupt: export it again.</source>
        <translation>Misura del piede: il triangolo %1 fa riferimento al vertice %2, ma la mesh ha %3 vertici. Il file della mesh è danneggiato: esportalo di nuovo.</translation>
    </message>
    <message>
        <source>Foot measurement: vertex %1 has a non-finite coordinate (NaN or infinity), so no length can be measured. The reconstruction failed there: clean the mesh or reconstruct it again.</source>
        <translation>Misura del piede: il vertice %1 ha una coordinata non finita (NaN o infinito), quindi non è possibile misurare alcuna lunghezza. La ricostruzione non è riuscita in quel punto: pulisci la mesh o ricostruiscila.</translation>
    </message>
    <message>
        <source>Foot measurement: the mesh does not stand on the platform: its lowest point is at y = %1 mm, expected 0 ± %2 mm. Heights and the sole outline are measured from y = 0: bring the mesh into the world frame of the rig (Y up, sole on y = 0) or move it down onto the platform.</source>
        <translation>Misura del piede: la mesh non poggia sulla piattaforma: il suo punto più basso è a y = %1 mm, invece di 0 ± %2 mm. Le altezze e il contorno plantare sono misurati a partire da y = 0: porta la mesh nel sistema di riferimento mondo del dispositivo (Y verso l&apos;alto, pianta su y = 0) oppure abbassala sulla piattaforma.</translation>
    </message>
    <message>
        <source>Foot measurement: fewer than three mesh points lie below %1 mm, so the sole outline cannot be drawn. Check that the mesh is a foot standing on the platform.</source>
        <translation>Misura del piede: meno di tre punti della mesh si trovano sotto %1 mm, quindi non è possibile tracciare il contorno plantare. Verifica che la mesh rappresenti un piede appoggiato sulla piattaforma.</translation>
    </message>
    <message>
        <source>Foot measurement: the mesh is %1 mm long, outside the %2-%3 mm of a foot. Check that it holds one foot in millimetres (a mesh in metres needs a scale of 1000), not both feet or other objects, or widen min_foot_length_mm/max_foot_length_mm.</source>
        <translation>Misura del piede: la mesh è lunga %1 mm, fuori dall&apos;intervallo %2-%3 mm di un piede. Verifica che contenga un solo piede in millimetri (una mesh in metri richiede una scala di 1000), non entrambi i piedi o altri oggetti, oppure amplia min_foot_length_mm/max_foot_length_mm.</translation>
    </message>
    <message>
        <source>Foot measurement: the foot&apos;s long axis is %1 degrees from the platform&apos;s heel-to-toe axis (Z), more than %2. Place or rotate the mesh so that the foot points along +Z (world frame: Y up, Z heel to toe).</source>
        <translation>Misura del piede: l&apos;asse longitudinale del piede forma un angolo di %1 gradi con l&apos;asse tallone-dita della piattaforma (Z), più di %2. Posiziona o ruota la mesh in modo che il piede sia orientato lungo +Z (sistema di riferimento mondo: Y verso l&apos;alto, Z dal tallone alle dita).</translation>
    </message>
    <message>
        <source>Foot measurement: no sole outline point lies in the ball band (%1-%2 of the foot length). Check ball_from_fraction and ball_to_fraction.</source>
        <translation>Misura del piede: nessun punto del contorno plantare si trova nella fascia metatarsale (%1-%2 della lunghezza del piede). Verifica ball_from_fraction e ball_to_fraction.</translation>
    </message>
    <message>
        <source>Foot measurement: the sole outline has no point on the second toe&apos;s line (%1 of the foot width from the medial border). Check second_toe_fraction.</source>
        <translation>Misura del piede: il contorno plantare non ha alcun punto sulla linea del secondo dito (a %1 della larghezza del piede dal margine mediale). Verifica second_toe_fraction.</translation>
    </message>
    <message>
        <source>the foot axis (pternion to second toe) did not settle in %1 iterations; foot length and width may be off by a fraction of a mm</source>
        <translation>l&apos;asse del piede (dallo pternion al secondo dito) non si è stabilizzato in %1 iterazioni; lunghezza e larghezza del piede potrebbero discostarsi di una frazione di mm</translation>
    </message>
    <message>
        <source>Foot measurement: the foot axis is %1 degrees from the platform&apos;s heel-to-toe axis (Z), more than %2. Rotate the mesh so that the foot points along +Z.</source>
        <translation>Misura del piede: l&apos;asse del piede forma un angolo di %1 gradi con l&apos;asse tallone-dita della piattaforma (Z), più di %2. Ruota la mesh in modo che il piede sia orientato lungo +Z.</translation>
    </message>
    <message>
        <source>Foot measurement: the foot is wider near its -Z end (%1 mm) than at the ball (%2 mm), so its heel seems to point towards +Z. Turn the mesh so that the toes point along +Z (world frame: Z heel to toe).</source>
        <translation>Misura del piede: il piede è più largo vicino all&apos;estremità -Z (%1 mm) che a livello metatarsale (%2 mm), quindi il tallone sembra rivolto verso +Z. Gira la mesh in modo che le dita siano rivolte lungo +Z (sistema di riferimento mondo: Z dal tallone alle dita).</translation>
    </message>
    <message>
        <source>Foot measurement: instep_rule &apos;%1&apos; is not known: use &apos;transverse&apos; or &apos;p6_p7&apos;.</source>
        <translation>Misura del piede: instep_rule «%1» non riconosciuto: usa «transverse» o «p6_p7».</translation>
    </message>
    <message>
        <source>instep girth: the sole outline is degenerate</source>
        <translation>circonferenza del collo del piede: il contorno plantare è degenere</translation>
    </message>
    <message>
        <source>instep girth: no plane through the instep point cuts a closed loop; check P6 (and P7) and that the mesh is closed</source>
        <translation>circonferenza del collo del piede: nessun piano passante per il punto del collo del piede taglia un anello chiuso; verifica P6 (e P7) e che la mesh sia chiusa</translation>
    </message>
    <message>
        <source>Foot side &apos;%1&apos; is not known: use &apos;left&apos; or &apos;right&apos;.</source>
        <translation>Lato del piede «%1» non riconosciuto: usa «left» o «right».</translation>
    </message>
    <message>
        <source>Foot measurement: the vertical plane through the foot axis does not meet the top of the foot at %1 (%2 mm from the heel). The mesh has a hole there or is not a whole foot: repair the mesh or adjust the option.</source>
        <translation>Misura del piede: il piano verticale passante per l&apos;asse del piede non incontra il dorso del piede in %1 (a %2 mm dal tallone). La mesh ha un foro in quel punto o non rappresenta un piede intero: ripara la mesh o modifica l&apos;opzione.</translation>
    </message>
    <message>
        <source>the dorsum never gets steeper than %1 degrees (no ankle in the mesh?): P8 for the short heel girth is taken at %2 of the foot length</source>
        <translation>il dorso del piede non supera mai una pendenza di %1 gradi (caviglia assente nella mesh?): P8 per la circonferenza corta del tallone viene preso a %2 della lunghezza del piede</translation>
    </message>
    <message>
        <source>the heights do not rise from the metatarsus to the talus (H1 %1, H2 %2, H3 %3 mm): check P5-P7</source>
        <translation>le altezze non aumentano dal metatarso all&apos;astragalo (H1 %1, H2 %2, H3 %3 mm): verifica P5-P7</translation>
    </message>
    <message>
        <source>%1 foot: it stands on the %2 half of the platform (centroid x = %3 mm)</source>
        <translation>piede %1: poggia sulla metà %2 della piattaforma (baricentro x = %3 mm)</translation>
    </message>
    <message>
        <source>%1 foot: it stands across the platform&apos;s centre line (centroid x = %2 mm), so the side was taken from the longest toe, %3 mm to the %4 of the ball&apos;s mid-line</source>
        <translation>piede %1: è a cavallo della linea centrale della piattaforma (baricentro x = %2 mm), quindi il lato è stato dedotto dal dito più lungo, a %3 mm sul lato %4 della linea mediana metatarsale</translation>
    </message>
    <message>
        <source>Foot measurement: a landmark has a non-finite coordinate. Detect the landmarks again or place them on the mesh.</source>
        <translation>Misura del piede: un punto di repere ha una coordinata non finita. Rileva di nuovo i punti di repere o posizionali sulla mesh.</translation>
    </message>
    <message>
        <source>Foot measurement: the foot axis is vertical or zero. Detect the landmarks again.</source>
        <translation>Misura del piede: l&apos;asse del piede è verticale o nullo. Rileva di nuovo i punti di repere.</translation>
    </message>
    <message>
        <source>%1: the plane cuts no closed loop of the mesh (hole or landmark off the surface); the girth is not measured</source>
        <translation>%1: il piano non taglia alcun anello chiuso della mesh (foro o punto di repere fuori dalla superficie); la circonferenza non viene misurata</translation>
    </message>
    <message>
        <source>measurements.json: key &apos;%1&apos; is missing or is not %2. Write the file again from the foot measurement, or add the key.</source>
        <translation>measurements.json: la chiave «%1» manca o non è del tipo previsto (%2). Riscrivi il file a partire dalla misura del piede oppure aggiungi la chiave.</translation>
    </message>
</context>
<context>
    <name>pedis::measurement::FootMeasurements</name>
    <message>
        <source>%1 foot: L %2 mm, W %3 mm, girths (tape) ball %4, instep %5, short heel %6 mm, heights H1 %7, H2 %8, H3 %9 mm</source>
        <translation>piede %1: lunghezza %2 mm, larghezza %3 mm, circonferenze (a nastro) metatarsale %4, collo del piede %5, corta del tallone %6 mm, altezze H1 %7, H2 %8, H3 %9 mm</translation>
    </message>
</context>
<context>
    <name>pedis::reconstruction</name>
    <message>
        <source>Split into feet: there are no camera clouds; run the depth-to-clouds stage on a capture first.</source>
        <translation>Separazione dei piedi: non ci sono nuvole di punti delle telecamere; esegui prima la fase di conversione della profondità in nuvole di punti su un&apos;acquisizione.</translation>
    </message>
    <message>
        <source>Split into feet: the cloud of %1 holds a point that is not a number (point %2); check the depth images and the camera calibration.</source>
        <translation>Separazione dei piedi: la nuvola di punti di %1 contiene un punto che non è un numero (punto %2); verifica le immagini di profondità e la calibrazione delle telecamere.</translation>
    </message>
    <message>
        <source>Split into feet: the camera clouds are empty; check that the cameras see the platform and that the band-pass range suits the rig.</source>
        <translation>Separazione dei piedi: le nuvole di punti delle telecamere sono vuote; verifica che le telecamere inquadrino la piattaforma e che l&apos;intervallo passa-banda sia adatto al sistema.</translation>
    </message>
    <message>
        <source>Split into feet: no foot found on the platform (%1 points above it inside the effective area); ask the subject to stand on the platform&apos;s centre.</source>
        <translation>Separazione dei piedi: nessun piede trovato sulla piattaforma (%1 punti sopra di essa all&apos;interno dell&apos;area utile); chiedi al soggetto di posizionarsi al centro della piattaforma.</translation>
    </message>
    <message>
        <source>Split into feet: only one foot found - the %1 foot has %2 points (at least %3 needed); ask the subject to stand with both feet on the platform, the left foot on the +X half.</source>
        <translation>Separazione dei piedi: trovato un solo piede - il piede %1 ha %2 punti (ne servono almeno %3); chiedi al soggetto di stare con entrambi i piedi sulla piattaforma, il piede sinistro sulla metà +X.</translation>
    </message>
    <message>
        <source>left</source>
        <translation>sinistro</translation>
    </message>
    <message>
        <source>right</source>
        <translation>destro</translation>
    </message>
    <message>
        <source>Split into feet: the feet touch or cross the platform&apos;s mid-line (%1 of %2 points within %3 mm of x = 0); ask the subject to stand with the feet apart, one on each side of the mid-line.</source>
        <translation>Separazione dei piedi: i piedi si toccano o attraversano la linea mediana della piattaforma (%1 punti su %2 entro %3 mm da x = 0); chiedi al soggetto di tenere i piedi separati, uno per lato rispetto alla linea mediana.</translation>
    </message>
    <message>
        <source>Split into feet: the %1 foot reaches outside the %2 mm effective area (%3 of its %4 points); ask the subject to stand on the platform&apos;s centre.</source>
        <translation>Separazione dei piedi: il piede %1 esce dall&apos;area utile di %2 mm (%3 dei suoi %4 punti); chiedi al soggetto di posizionarsi al centro della piattaforma.</translation>
    </message>
    <message>
        <source>Split into feet: the %1 foot has only %2 points (at least %3 needed); check the clouds and their units.</source>
        <translation>Separazione dei piedi: il piede %1 ha solo %2 punti (ne servono almeno %3); controlla le nuvole e le loro unità.</translation>
    </message>
    <message>
        <source>Split into feet: no floor found in any view within %1 mm and %2 degrees of the nominal floor y = 0; for clouds without a floor set register.floor=nominal (the floor is then y = 0 as given).</source>
        <translation>Separazione dei piedi: nessun pavimento trovato in alcuna vista entro %1 mm e %2 gradi dal pavimento nominale y = 0; per nuvole senza pavimento impostare register.floor=nominal (il pavimento è allora y = 0 come dato).</translation>
    </message>
    <message>
        <source>nominal (y = 0 as given)</source>
        <translation>nominale (y = 0 come dato)</translation>
    </message>
    <message>
        <source>no points to match</source>
        <translation>nessun punto da abbinare</translation>
    </message>
    <message>
        <source>too few points for features at a %1 mm leaf (view %2, model %3)</source>
        <translation>troppo pochi punti per i descrittori con una maglia di %1 mm (vista %2, modello %3)</translation>
    </message>
    <message>
        <source>no feature match puts %1 % of the view within %2 mm of the model</source>
        <translation>nessuna corrispondenza di descrittori porta il %1 % della vista entro %2 mm dal modello</translation>
    </message>
    <message>
        <source>the best feature match moves the view by %1 mm and %2 degrees, beyond the bounds (%3 mm, %4 degrees)</source>
        <translation>la migliore corrispondenza di descrittori sposta la vista di %1 mm e %2 gradi, oltre i limiti (%3 mm, %4 gradi)</translation>
    </message>
    <message>
        <source>%1 points within %2 mm of y = 0, at least %3 needed</source>
        <translation>%1 punti entro %2 mm da y = 0, almeno %3 necessari</translation>
    </message>
    <message>
        <source>no plane with %1 points within %2 mm (best: %3)</source>
        <translation>nessun piano con %1 punti entro %2 mm (migliore: %3)</translation>
    </message>
    <message>
        <source>degenerate plane</source>
        <translation>piano degenere</translation>
    </message>
    <message>
        <source>the best plane (tilt %1 deg, height %2 mm) is outside the tolerance</source>
        <translation>il piano migliore (inclinazione %1°, altezza %2 mm) è fuori tolleranza</translation>
    </message>
    <message>
        <source>the best plane covers %1 cm2, at least %2 cm2 needed (no floor in view?)</source>
        <translation>il piano migliore copre %1 cm2, almeno %2 cm2 necessari (nessun pavimento nella vista?)</translation>
    </message>
    <message>
        <source>no view has a floor</source>
        <translation>nessuna vista ha un pavimento</translation>
    </message>
    <message>
        <source>Split into feet: no foot found on the platform (%1 points above it; %2); ask the subject to stand on the floor in view of the cameras, and check the clouds&apos; units.</source>
        <translation>Separazione dei piedi: nessun piede trovato sulla piattaforma (%1 punti sopra di essa; %2); chiedere al soggetto di stare sul pavimento nel campo delle telecamere e controllare le unità delle nuvole.</translation>
    </message>
    <message>
        <source>none below the ankle cut</source>
        <translation>nessuno sotto il taglio della caviglia</translation>
    </message>
    <message>
        <source>the feet touch at one place (%1 mm at the sole); split by their legs</source>
        <translation>i piedi si toccano in un punto (%1 mm alla pianta); separati dalle gambe</translation>
    </message>
    <message>
        <source>Split into feet: the feet touch - one cluster on the floor is %1 x %2 mm, too wide for one foot (breadth over length above %3)%4; ask the subject to stand with the feet apart (at least %5 mm between them).</source>
        <translation>Separazione dei piedi: i piedi si toccano - un gruppo sul pavimento misura %1 x %2 mm, troppo largo per un piede (larghezza su lunghezza sopra %3)%4; chiedere al soggetto di tenere i piedi separati (almeno %5 mm tra loro).</translation>
    </message>
    <message>
        <source>, in contact along %1 mm</source>
        <translation>, in contatto per %1 mm</translation>
    </message>
    <message>
        <source>%1 clusters, %2 standing on the floor, none with a sole outline %3-%4 mm long</source>
        <translation>%1 gruppi, %2 appoggiati al pavimento, nessuno con un contorno plantare lungo %3-%4 mm</translation>
    </message>
    <message>
        <source>Split into feet: only one foot found - the %1 foot is missing (one cluster standing on the floor, %2 mm long, taken for the %3 foot); ask the subject to stand with both feet on the platform, the left foot on the +X half, or set register.feet=left or right for clouds of one foot.</source>
        <translation>Separazione dei piedi: trovato un solo piede - manca il piede %1 (un gruppo appoggiato al pavimento, lungo %2 mm, preso per il piede %3); chiedere al soggetto di stare con entrambi i piedi sulla piattaforma, il sinistro sulla metà +X, oppure impostare register.feet=left o right per nuvole di un solo piede.</translation>
    </message>
    <message>
        <source>given (feet=%1); anatomy: %2</source>
        <translation>dato (feet=%1); anatomia: %2</translation>
    </message>
    <message>
        <source>the %1 foot&apos;s anatomy (%2) suggests the other side; kept as given (feet=%1)</source>
        <translation>l&apos;anatomia del piede %1 (%2) suggerisce l&apos;altro lato; mantenuto come dato (feet=%1)</translation>
    </message>
    <message>
        <source>rig convention: the left foot is the one on +X</source>
        <translation>convenzione del sistema: il piede sinistro è quello su +X</translation>
    </message>
    <message>
        <source>anatomy (%1), pair %2</source>
        <translation>anatomia (%1), coppia %2</translation>
    </message>
    <message>
        <source>both feet&apos;s anatomy points to the same side; the pair decided</source>
        <translation>l&apos;anatomia di entrambi i piedi indica lo stesso lato; ha deciso la coppia</translation>
    </message>
    <message>
        <source>reference</source>
        <translation>riferimento</translation>
    </message>
    <message>
        <source>no points of this foot</source>
        <translation>nessun punto di questo piede</translation>
    </message>
    <message>
        <source>only %1 points at the %2 mm voxel grid</source>
        <translation>solo %1 punti sulla griglia di voxel di %2 mm</translation>
    </message>
    <message>
        <source>ICP diverged</source>
        <translation>l&apos;ICP è divergente</translation>
    </message>
    <message>
        <source>its best fit moves it by %1 mm and %2 degrees, beyond max_pose_error_mm %3 and max_pose_error_deg %4</source>
        <translation>il suo miglior adattamento la sposta di %1 mm e %2 gradi, oltre max_pose_error_mm %3 e max_pose_error_deg %4</translation>
    </message>
    <message>
        <source>overlap %1 after ICP, below min_overlap %2</source>
        <translation>sovrapposizione %1 dopo l&apos;ICP, sotto min_overlap %2</translation>
    </message>
    <message>
        <source>rms %1 mm after ICP, above max_rms_mm %2</source>
        <translation>rms %1 mm dopo l&apos;ICP, sopra max_rms_mm %2</translation>
    </message>
    <message>
        <source>; global step: %1</source>
        <translation>; passo globale: %1</translation>
    </message>
    <message>
        <source>subject aligned before the split: %1 of %2 views</source>
        <translation>soggetto allineato prima della separazione: %1 viste su %2</translation>
    </message>
    <message>
        <source>subject aligned before the split: %1 of %2 views (refused and left out: %3)</source>
        <translation>soggetto allineato prima della separazione: %1 viste su %2 (rifiutate ed escluse: %3)</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>%1: no floor found (%2); the view is left out (its floor could not be told from the feet)</source>
        <translation>%1: nessun pavimento trovato (%2); la vista è esclusa (il suo pavimento non si distingue dai piedi)</translation>
    </message>
</context>
<context>
    <name>pedis::reconstruction::FeetClouds</name>
    <message>
        <source>left foot %1 points, right foot %2 points, ICP rms up to %3 mm</source>
        <translation>piede sinistro %1 punti, piede destro %2 punti, rms ICP fino a %3 mm</translation>
    </message>
    <message>
        <source>left</source>
        <translation>sinistro</translation>
    </message>
    <message>
        <source>right</source>
        <translation>destro</translation>
    </message>
    <message>
        <source>; views refused (not merged): %1</source>
        <translation>; viste rifiutate (non unite): %1</translation>
    </message>
    <message>
        <source>; floor fitted in %1 of %2 views (tilt up to %3 deg, height up to %4 mm)</source>
        <translation>; pavimento adattato in %1 di %2 viste (inclinazione fino a %3°, altezza fino a %4 mm)</translation>
    </message>
    <message>
        <source>; floor y = 0 as given</source>
        <translation>; pavimento y = 0 come dato</translation>
    </message>
    <message>
        <source>; %1 foot by %2 (confidence %3)</source>
        <translation>; piede %1 per %2 (confidenza %3)</translation>
    </message>
    <message>
        <source>; subject aligned before the split in %1 of %2 views</source>
        <translation>; soggetto allineato prima della separazione in %1 viste su %2</translation>
    </message>
</context>
<context>
    <name>pedis::reconstruction::RegisterFeetStage</name>
    <message>
        <source>Split and register the feet (ICP, MLS)</source>
        <translation>Separa e registra i piedi (ICP, MLS)</translation>
    </message>
    <message>
        <source>fine_correspondence_mm must not exceed max_correspondence_mm</source>
        <translation>fine_correspondence_mm non deve superare max_correspondence_mm</translation>
    </message>
    <message>
        <source>mls_radius_mm must be at least twice output_voxel_mm</source>
        <translation>mls_radius_mm deve essere almeno il doppio di output_voxel_mm</translation>
    </message>
</context>
<context>
    <name>pedis::simulation::SimulatedColourSource</name>
    <message>
        <source>Simulated colour rig (5 cameras, %1 x %2, blue booth)</source>
        <translation>Sistema a colori simulato (5 telecamere, %1 x %2, cabina blu)</translation>
    </message>
</context>
<context>
    <name>pedis::simulation::SimulatedLineGridSource</name>
    <message>
        <source>Simulated colour rig (5 cameras) facing the line-grid pattern</source>
        <translation>Sistema a colori simulato (5 telecamere) davanti al modello a linee</translation>
    </message>
</context>
<context>
    <name>pedis::simulation::SimulatedRgbdSource</name>
    <message>
        <source>Simulated RGB-D rig (4 x SR300, 640 x 480, 30 fps per camera)</source>
        <translation>Sistema RGB-D simulato (4 x SR300, 640 x 480, 30 fps per telecamera)</translation>
    </message>
</context>
<context>
    <name>pedis::simulation::SimulatedWoundCamera</name>
    <message>
        <source>Simulated wound camera (leg with an ulcer and a marker)</source>
        <translation>Fotocamera per ferite simulata (gamba con un&apos;ulcera e un marcatore)</translation>
    </message>
    <message>
        <source>Simulated wound camera (printed chessboard)</source>
        <translation>Fotocamera per ferite simulata (scacchiera stampata)</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::CalibrationWizard</name>
    <message>
        <source>Calibrate the RGB-D rig (tower block)</source>
        <translation>Calibrare il sistema RGB-D (blocco a torre)</translation>
    </message>
    <message>
        <source>Calibrate the colour rig (line-grid pattern)</source>
        <translation>Calibrare il sistema a colori (modello a linee)</translation>
    </message>
    <message>
        <source>Capturing, one camera after another...</source>
        <translation>Acquisizione, una telecamera dopo l&apos;altra...</translation>
    </message>
    <message>
        <source>%1: frame %2 of %3</source>
        <translation>%1: immagine %2 di %3</translation>
    </message>
    <message>
        <source>Every camera is captured and checked: press Next for the results.</source>
        <translation>Tutte le telecamere sono acquisite e verificate: premere Avanti per i risultati.</translation>
    </message>
    <message>
        <source>Capture stopped: %1</source>
        <translation>Acquisizione interrotta: %1</translation>
    </message>
    <message>
        <source>Place the tower block</source>
        <translation>Posizionare il blocco a torre</translation>
    </message>
    <message>
        <source>Place the line-grid pattern</source>
        <translation>Posizionare il modello a linee</translation>
    </message>
    <message>
        <source>Stand the tower block in the middle of the platform, one side turned towards each camera, so that every camera sees the five marks of its side. Nobody on the platform; keep the block still during the capture.</source>
        <translation>Collocare il blocco a torre al centro della piattaforma, con una faccia rivolta verso ciascuna telecamera, così che ogni telecamera veda i cinque segni della sua faccia. Nessuno sulla piattaforma; il blocco deve restare fermo durante l&apos;acquisizione.</translation>
    </message>
    <message>
        <source>Put the line-grid pattern in the middle of the booth floor, its faces turned towards the cameras as on the picture. Keep the booth lit as for a scan and the pattern still during the capture.</source>
        <translation>Collocare il modello a linee al centro del pavimento della cabina, con le facce rivolte verso le telecamere come nell&apos;immagine. Mantenere l&apos;illuminazione di una scansione e il modello fermo durante l&apos;acquisizione.</translation>
    </message>
    <message>
        <source>A camera passes when the mean distance of its five marks from the block drawing is at most this (RGB-D document §5.1 reports 0.95 mm)</source>
        <translation>Una telecamera è accettata quando la distanza media dei suoi cinque segni dal disegno del blocco non supera questo valore (il documento RGB-D §5.1 riporta 0,95 mm)</translation>
    </message>
    <message>
        <source>A camera passes when its reprojection RMS over the matched intersections is at most this</source>
        <translation>Una telecamera è accettata quando l&apos;RMS di riproiezione sulle intersezioni abbinate non supera questo valore</translation>
    </message>
    <message>
        <source>Pass threshold</source>
        <translation>Soglia di accettazione</translation>
    </message>
    <message>
        <source>Capture</source>
        <translation>Acquisizione</translation>
    </message>
    <message>
        <source>%v of %m frames</source>
        <translation>%v immagini di %m</translation>
    </message>
    <message>
        <source>Results per camera</source>
        <translation>Risultati per telecamera</translation>
    </message>
    <message>
        <source>Camera</source>
        <translation>Telecamera</translation>
    </message>
    <message>
        <source>Found</source>
        <translation>Trovati</translation>
    </message>
    <message>
        <source>Residual</source>
        <translation>Residuo</translation>
    </message>
    <message>
        <source>Max</source>
        <translation>Max</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>Risultato</translation>
    </message>
    <message>
        <source>Retry this camera</source>
        <translation>Ripetere questa telecamera</translation>
    </message>
    <message>
        <source>Capture and check the selected camera again; the others are kept</source>
        <translation>Acquisire e verificare di nuovo la telecamera scelta; le altre sono mantenute</translation>
    </message>
    <message>
        <source>capturing...</source>
        <translation>acquisizione...</translation>
    </message>
    <message>
        <source>not captured</source>
        <translation>non acquisita</translation>
    </message>
    <message>
        <source>failed: %1</source>
        <translation>non riuscita: %1</translation>
    </message>
    <message>
        <source>pass</source>
        <translation>accettata</translation>
    </message>
    <message>
        <source>above the threshold</source>
        <translation>sopra la soglia</translation>
    </message>
    <message>
        <source>Capturing...</source>
        <translation>Acquisizione...</translation>
    </message>
    <message>
        <source>All %1 cameras pass (threshold %2 %3): press Finish to save.</source>
        <translation>Tutte le %1 telecamere sono accettate (soglia %2 %3): premere Fine per salvare.</translation>
    </message>
    <message>
        <source>%1 of %2 cameras pass; retry the others (select one, Retry).</source>
        <translation>%1 telecamere su %2 accettate; ripetere le altre (sceglierne una, Ripetere).</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::CameraPreviewGrid</name>
    <message>
        <source>connecting</source>
        <translation>connessione</translation>
    </message>
    <message>
        <source>streaming</source>
        <translation>in streaming</translation>
    </message>
    <message>
        <source>stopped</source>
        <translation>ferma</translation>
    </message>
    <message>
        <source>disconnected</source>
        <translation>scollegata</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>guasta</translation>
    </message>
    <message>
        <source>no frames for %1 s (disconnected?)</source>
        <translation>nessuna immagine da %1 s (scollegata?)</translation>
    </message>
    <message>
        <source>%1 fps, %2</source>
        <translation>%1 fps, %2</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::CameraPreviewTile</name>
    <message>
        <source>waiting for frames...</source>
        <translation>in attesa di immagini...</translation>
    </message>
    <message>
        <source>mm</source>
        <translation>mm</translation>
    </message>
    <message>
        <source>disconnected</source>
        <translation>scollegata</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::CaptureDialog</name>
    <message>
        <source>Capture</source>
        <translation>Acquisizione</translation>
    </message>
    <message>
        <source>Please stand still on the platform: the cameras capture one after another.</source>
        <translation>Restare fermi sulla piattaforma: le telecamere acquisiscono una dopo l&apos;altra.</translation>
    </message>
    <message>
        <source>%v of %m frames</source>
        <translation>%v immagini di %m</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Annulla</translation>
    </message>
    <message>
        <source>%1: frame %2 of %3</source>
        <translation>%1: immagine %2 di %3</translation>
    </message>
    <message>
        <source>The capture stopped.</source>
        <translation>L&apos;acquisizione si è interrotta.</translation>
    </message>
    <message>
        <source>You may step off the platform.</source>
        <translation>Può scendere dalla piattaforma.</translation>
    </message>
    <message>
        <source>All frames are taken; saving them and processing continue in the background.</source>
        <translation>Tutte le immagini sono acquisite; il salvataggio e l&apos;elaborazione continuano in background.</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Chiudi</translation>
    </message>
    <message>
        <source>The frames could not be saved: %1</source>
        <translation>Impossibile salvare le immagini: %1</translation>
    </message>
    <message>
        <source>Saved in %1; processing runs on the workers.</source>
        <translation>Salvato in %1; l&apos;elaborazione prosegue in background.</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::ChessboardPicture</name>
    <message>
        <source>%1 x %2 inner corners (red), squares %3 mm</source>
        <translation>%1 x %2 angoli interni (in rosso), quadrati di %3 mm</translation>
    </message>
    <message>
        <source>10-15 photos: straight and tilted 20-40 degrees, the board near every corner</source>
        <translation>10-15 foto: frontali e inclinate di 20-40 gradi, la scacchiera vicino a ogni angolo</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::ChessboardWizard</name>
    <message>
        <source>Calibrate the wound camera (chessboard)</source>
        <translation>Calibra la fotocamera delle ferite (scacchiera)</translation>
    </message>
    <message>
        <source>The chessboard</source>
        <translation>La scacchiera</translation>
    </message>
    <message>
        <source>Print the chessboard flat (no scaling), measure a square with a ruler and enter the pattern below. Take 10 to 15 photos with the camera and zoom used for the wounds: the whole board in every photo, in focus, seen straight on and tilted 20 to 40 degrees to each side, near the middle and near each corner of the frame. At least %1 photos must show the whole board.</source>
        <translation>Stampare la scacchiera in piano (senza ridimensionamento), misurare un quadrato con un righello e inserire lo schema qui sotto. Scattare da 10 a 15 foto con la fotocamera e lo zoom usati per le ferite: la scacchiera intera in ogni foto, a fuoco, vista di fronte e inclinata di 20-40 gradi su ogni lato, al centro e vicino a ogni angolo dell&apos;inquadratura. Almeno %1 foto devono mostrare la scacchiera intera.</translation>
    </message>
    <message>
        <source>Inner corners along a row: the squares of a row minus one</source>
        <translation>Angoli interni lungo una riga: i quadrati di una riga meno uno</translation>
    </message>
    <message>
        <source>Inner corners along a column: the squares of a column minus one</source>
        <translation>Angoli interni lungo una colonna: i quadrati di una colonna meno uno</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>Side of one printed square, measured on the print</source>
        <translation>Lato di un quadrato stampato, misurato sulla stampa</translation>
    </message>
    <message>
        <source>Inner corners, square side</source>
        <translation>Angoli interni, lato del quadrato</translation>
    </message>
    <message>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <source>The calibration passes when its RMS reprojection error over every corner is at most this (good photos give 0.2-0.5 px)</source>
        <translation>La calibrazione è superata quando il suo errore di riproiezione RMS su tutti gli angoli non supera questo valore (foto buone danno 0,2-0,5 px)</translation>
    </message>
    <message>
        <source>Pass threshold (RMS)</source>
        <translation>Soglia di accettazione (RMS)</translation>
    </message>
    <message>
        <source>Wide-angle lens (third radial coefficient k3)</source>
        <translation>Obiettivo grandangolare (terzo coefficiente radiale k3)</translation>
    </message>
    <message>
        <source>Square pixels (fx = fy)</source>
        <translation>Pixel quadrati (fx = fy)</translation>
    </message>
    <message>
        <source>Lens model</source>
        <translation>Modello dell&apos;obiettivo</translation>
    </message>
    <message>
        <source>Chessboard photos</source>
        <translation>Foto della scacchiera</translation>
    </message>
    <message>
        <source>Photo</source>
        <translation>Foto</translation>
    </message>
    <message>
        <source>Board</source>
        <translation>Scacchiera</translation>
    </message>
    <message>
        <source>Corners</source>
        <translation>Angoli</translation>
    </message>
    <message>
        <source>Add photos...</source>
        <translation>Aggiungi foto...</translation>
    </message>
    <message>
        <source>Capture</source>
        <translation>Acquisisci</translation>
    </message>
    <message>
        <source>Take the camera&apos;s current frame as a calibration photo</source>
        <translation>Usa il fotogramma attuale della fotocamera come foto di calibrazione</translation>
    </message>
    <message>
        <source>Drop</source>
        <translation>Scarta</translation>
    </message>
    <message>
        <source>Leave the selected photo out</source>
        <translation>Escludi la foto selezionata</translation>
    </message>
    <message>
        <source>Live view of %1</source>
        <translation>Vista dal vivo di %1</translation>
    </message>
    <message>
        <source>Images (*.png *.jpg *.jpeg *.bmp *.tif *.tiff)</source>
        <translation>Immagini (*.png *.jpg *.jpeg *.bmp *.tif *.tiff)</translation>
    </message>
    <message>
        <source>Calibration result</source>
        <translation>Risultato della calibrazione</translation>
    </message>
    <message>
        <source>Reprojection error</source>
        <translation>Errore di riproiezione</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>Risultato</translation>
    </message>
    <message>
        <source>Drop this photo</source>
        <translation>Scarta questa foto</translation>
    </message>
    <message>
        <source>Leave the selected photo out and calibrate again</source>
        <translation>Escludi la foto selezionata e calibra di nuovo</translation>
    </message>
    <message>
        <source>Retry this photo</source>
        <translation>Rifai questa foto</translation>
    </message>
    <message>
        <source>Replace the selected photo by a new capture (or another file) and calibrate again</source>
        <translation>Sostituisci la foto selezionata con una nuova acquisizione (o un altro file) e calibra di nuovo</translation>
    </message>
    <message>
        <source>Browse...</source>
        <translation>Sfoglia...</translation>
    </message>
    <message>
        <source>Save camera file as</source>
        <translation>Salva il file della fotocamera come</translation>
    </message>
    <message>
        <source>Camera file</source>
        <translation>File della fotocamera</translation>
    </message>
    <message>
        <source>Camera (*.json)</source>
        <translation>Fotocamera (*.json)</translation>
    </message>
    <message>
        <source>No frame from the camera yet; wait for the live view, then capture.</source>
        <translation>Ancora nessun fotogramma dalla fotocamera; attendere la vista dal vivo, poi acquisire.</translation>
    </message>
    <message>
        <source>Cannot create %1; choose a folder you may write to.</source>
        <translation>Impossibile creare %1; scegliere una cartella in cui si può scrivere.</translation>
    </message>
    <message>
        <source>Captured %1</source>
        <translation>Acquisita %1</translation>
    </message>
    <message>
        <source>Replace the photo</source>
        <translation>Sostituisci la foto</translation>
    </message>
    <message>
        <source>Looking for the board...</source>
        <translation>Ricerca della scacchiera...</translation>
    </message>
    <message>
        <source>%1: all %2 inner corners found (sharpness %3)</source>
        <translation>%1: trovati tutti i %2 angoli interni (nitidezza %3)</translation>
    </message>
    <message>
        <source>%1: board not found: %2</source>
        <translation>%1: scacchiera non trovata: %2</translation>
    </message>
    <message>
        <source>detecting...</source>
        <translation>rilevamento...</translation>
    </message>
    <message>
        <source>found</source>
        <translation>trovata</translation>
    </message>
    <message>
        <source>not found</source>
        <translation>non trovata</translation>
    </message>
    <message>
        <source>Looking for the board in %1 photos...</source>
        <translation>Ricerca della scacchiera in %1 foto...</translation>
    </message>
    <message>
        <source>Board found in %1 of %2 photos: press Next to calibrate.</source>
        <translation>Scacchiera trovata in %1 di %2 foto: premere Avanti per calibrare.</translation>
    </message>
    <message>
        <source>Board found in %1 of %2 photos; at least %3 are needed (10-15 advised).</source>
        <translation>Scacchiera trovata in %1 di %2 foto; ne servono almeno %3 (consigliate 10-15).</translation>
    </message>
    <message>
        <source>not used: board not found</source>
        <translation>non usata: scacchiera non trovata</translation>
    </message>
    <message>
        <source>calibrating...</source>
        <translation>calibrazione...</translation>
    </message>
    <message>
        <source>ok</source>
        <translation>ok</translation>
    </message>
    <message>
        <source>above the threshold: drop or retry</source>
        <translation>sopra la soglia: scartare o rifare</translation>
    </message>
    <message>
        <source>Calibrating...</source>
        <translation>Calibrazione...</translation>
    </message>
    <message>
        <source>Not calibrated: %1</source>
        <translation>Non calibrata: %1</translation>
    </message>
    <message>
        <source>fx %1 px, fy %2 px, centre (%3, %4) px, k1 %5, k2 %6</source>
        <translation>fx %1 px, fy %2 px, centro (%3, %4) px, k1 %5, k2 %6</translation>
    </message>
    <message>
        <source>RMS %1 px from %2 photos: pass (threshold %3 px). %4. Press Finish to save.</source>
        <translation>RMS %1 px da %2 foto: superata (soglia %3 px). %4. Premere Fine per salvare.</translation>
    </message>
    <message>
        <source>RMS %1 px from %2 photos: above the threshold %3 px. Drop or retry the photos with the largest errors.</source>
        <translation>RMS %1 px da %2 foto: sopra la soglia di %3 px. Scartare o rifare le foto con gli errori maggiori.</translation>
    </message>
    <message>
        <source>%1 already exists. Replace this camera file?</source>
        <translation>%1 esiste già. Sostituire questo file della fotocamera?</translation>
    </message>
    <message>
        <source>Not saved: %1 is kept. Choose another file name.</source>
        <translation>Non salvato: %1 viene mantenuto. Scegliere un altro nome di file.</translation>
    </message>
    <message>
        <source>cannot create %1; choose a folder you may write to</source>
        <translation>impossibile creare %1; scegliere una cartella in cui si può scrivere</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::DetectionOverlay</name>
    <message>
        <source>no image</source>
        <translation>nessuna immagine</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::FollowUpChart</name>
    <message>
        <source>days since the first visit</source>
        <translation>giorni dalla prima visita</translation>
    </message>
    <message>
        <source>No values recorded for this metric yet.</source>
        <translation>Nessun valore registrato per questa misura.</translation>
    </message>
    <message numerus="yes">
        <source>%n visit(s); last: %1 %2 on day %3</source>
        <translation>
            <numerusform>%n visita; ultima: %1 %2 al giorno %3</numerusform>
            <numerusform>%n visite; ultima: %1 %2 al giorno %3</numerusform>
        </translation>
    </message>
    <message>
        <source>, %1 % from the first visit</source>
        <translation>, %1 % dalla prima visita</translation>
    </message>
    <message>
        <source>Area reduction at 4 weeks (day %1): %2 % (%3 the %4 % predictor of healing)</source>
        <translation>Riduzione dell&apos;area a 4 settimane (giorno %1): %2 % (%3 la soglia predittiva di guarigione del %4 %)</translation>
    </message>
    <message>
        <source>meets</source>
        <translation>raggiunge</translation>
    </message>
    <message>
        <source>below</source>
        <translation>sotto</translation>
    </message>
    <message>
        <source>Area reduction at 4 weeks: not available (%1)</source>
        <translation>Riduzione dell&apos;area a 4 settimane: non disponibile (%1)</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::FramingGuideView</name>
    <message>
        <source>waiting for the camera...</source>
        <translation>in attesa della fotocamera...</translation>
    </message>
    <message>
        <source>wound</source>
        <translation>ferita</translation>
    </message>
    <message>
        <source>marker</source>
        <translation>marcatore</translation>
    </message>
    <message>
        <source>sharp (%1)</source>
        <translation>nitida (%1)</translation>
    </message>
    <message>
        <source>blurred (%1 &lt; %2)</source>
        <translation>sfocata (%1 &lt; %2)</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::MeasurementTable</name>
    <message>
        <source>Measurement</source>
        <translation>Misura</translation>
    </message>
    <message>
        <source>Left</source>
        <translation>Sinistro</translation>
    </message>
    <message>
        <source>Right</source>
        <translation>Destro</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>Unità</translation>
    </message>
    <message>
        <source>Double-click a value to type it by hand; Delete resets it to the computed value. Bold on a tinted cell: edited by hand; italic: recomputed from moved landmarks.</source>
        <translation>Fai doppio clic su un valore per inserirlo a mano; Canc lo riporta al valore calcolato. Grassetto su cella colorata: inserito a mano; corsivo: ricalcolato da punti di repere spostati.</translation>
    </message>
    <message>
        <source>Reset to automatic</source>
        <translation>Ripristina automatico</translation>
    </message>
    <message>
        <source>Edited by hand (computed: %1 %2)</source>
        <translation>Inserito a mano (calcolato: %1 %2)</translation>
    </message>
    <message>
        <source>Recomputed from moved landmarks</source>
        <translation>Ricalcolato da punti di repere spostati</translation>
    </message>
    <message>
        <source>Automatic</source>
        <translation>Automatico</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a positive number of millimetres; type e.g. 231.5.</source>
        <translation>&apos;%1&apos; non è un numero positivo di millimetri; digita ad esempio 231,5.</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::OptionsForm</name>
    <message>
        <source>Select a stage in the stage list to change its options.</source>
        <translation>Seleziona una fase nell&apos;elenco per modificarne le opzioni.</translation>
    </message>
    <message>
        <source>Defaults</source>
        <translation>Predefiniti</translation>
    </message>
    <message>
        <source>Put every option of this stage back to its default (not applied until Apply and re-run).</source>
        <translation>Riporta ogni opzione di questa fase al valore predefinito (applicato solo con «Applica e riesegui»).</translation>
    </message>
    <message>
        <source>Apply and re-run</source>
        <translation>Applica e riesegui</translation>
    </message>
    <message>
        <source>Use these options and re-run this stage and the stages after it.</source>
        <translation>Usa queste opzioni e riesegui questa fase e quelle successive.</translation>
    </message>
    <message>
        <source>Range</source>
        <translation>Intervallo</translation>
    </message>
    <message>
        <source>%1: this stage has no options.</source>
        <translation>%1: questa fase non ha opzioni.</translation>
    </message>
    <message>
        <source>Options of %1</source>
        <translation>Opzioni di %1</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::PlacementPicture</name>
    <message>
        <source>Top view</source>
        <translation>Vista dall&apos;alto</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::SegmentationView</name>
    <message>
        <source>No segmentation yet: the overlays appear when the segmentation stage has run.</source>
        <translation>Nessuna segmentazione per ora: le sovrapposizioni compaiono quando la fase di segmentazione è stata eseguita.</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::VtkView</name>
    <message>
        <source>3D view</source>
        <translation>Vista 3D</translation>
    </message>
    <message>
        <source>Left drag rotates, middle or Shift+left drag pans, wheel or right drag zooms, R fits the view.</source>
        <translation>Trascina con il tasto sinistro per ruotare, con il tasto centrale o Maiusc+sinistro per spostare, usa la rotellina o trascina con il tasto destro per lo zoom, R adatta la vista.</translation>
    </message>
    <message>
        <source>No 3D view: %1</source>
        <translation>Nessuna vista 3D: %1</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::WoundCaptureDialog</name>
    <message>
        <source>Capture wound photos</source>
        <translation>Acquisisci foto della ferita</translation>
    </message>
    <message>
        <source>Put the wound inside the white rectangle and the printed marker inside the yellow box, on the skin beside the wound, 15-30 cm from the lens.</source>
        <translation>Mettere la ferita nel rettangolo bianco e il marcatore stampato nel riquadro giallo, sulla pelle accanto alla ferita, a 15-30 cm dall&apos;obiettivo.</translation>
    </message>
    <message>
        <source>Start again</source>
        <translation>Ricomincia</translation>
    </message>
    <message>
        <source>Forget the photos taken and take photo 1 again</source>
        <translation>Dimentica le foto scattate e scatta di nuovo la foto 1</translation>
    </message>
    <message>
        <source>Use these photos</source>
        <translation>Usa queste foto</translation>
    </message>
    <message>
        <source>No frame from the camera yet; check that it is connected.</source>
        <translation>Ancora nessun fotogramma dalla fotocamera; verificare che sia collegata.</translation>
    </message>
    <message>
        <source>The frame is blurred (sharpness %1 &lt; %2): hold the camera still and let it focus, then take the photo.</source>
        <translation>Il fotogramma è sfocato (nitidezza %1 &lt; %2): tenere ferma la fotocamera e lasciarla mettere a fuoco, poi scattare la foto.</translation>
    </message>
    <message>
        <source>Cannot create %1; choose a folder you may write to.</source>
        <translation>Impossibile creare %1; scegliere una cartella in cui si può scrivere.</translation>
    </message>
    <message>
        <source>Take photo 1</source>
        <translation>Scatta la foto 1</translation>
    </message>
    <message>
        <source>Take photo 2</source>
        <translation>Scatta la foto 2</translation>
    </message>
    <message>
        <source>Sharpness: no frame yet</source>
        <translation>Nitidezza: ancora nessun fotogramma</translation>
    </message>
    <message>
        <source>Sharpness %1: blurred (below %2); hold still, let the camera focus</source>
        <translation>Nitidezza %1: sfocata (sotto %2); stare fermi, lasciare mettere a fuoco la fotocamera</translation>
    </message>
    <message>
        <source>Sharpness %1: sharp (threshold %2)</source>
        <translation>Nitidezza %1: nitida (soglia %2)</translation>
    </message>
    <message>
        <source>Frame the wound in the rectangle and the marker in the box, hold still, then take photo 1.</source>
        <translation>Inquadrare la ferita nel rettangolo e il marcatore nel riquadro, stare fermi, poi scattare la foto 1.</translation>
    </message>
    <message>
        <source>Photo 1 taken. Now move the camera 3-5 cm sideways (10-20 degrees around the wound), keep the wound in the rectangle, and take photo 2.</source>
        <translation>Foto 1 scattata. Ora spostare la fotocamera di 3-5 cm di lato (10-20 gradi attorno alla ferita), tenere la ferita nel rettangolo e scattare la foto 2.</translation>
    </message>
    <message>
        <source>Both photos taken: use them, or start again.</source>
        <translation>Entrambe le foto scattate: usarle o ricominciare.</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::WoundImageView</name>
    <message>
        <source>polygon add</source>
        <translation>poligono aggiunta</translation>
    </message>
    <message>
        <source>polygon subtract</source>
        <translation>poligono sottrazione</translation>
    </message>
    <message>
        <source>brush add</source>
        <translation>pennello aggiunta</translation>
    </message>
    <message>
        <source>brush erase</source>
        <translation>pennello cancellazione</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::WoundImportDialog</name>
    <message>
        <source>Browse...</source>
        <translation>Sfoglia...</translation>
    </message>
    <message>
        <source>Import wound photos</source>
        <translation>Importa foto della ferita</translation>
    </message>
    <message>
        <source>Two or more photos of the wound, 10-20 degrees apart; the first is the one reviewed.</source>
        <translation>Almeno due foto della ferita, a 10-20 gradi di distanza; la prima è quella esaminata.</translation>
    </message>
    <message>
        <source>Add photos...</source>
        <translation>Aggiungi foto...</translation>
    </message>
    <message>
        <source>Wound photos</source>
        <translation>Foto della ferita</translation>
    </message>
    <message>
        <source>Images (*.jpg *.jpeg *.png)</source>
        <translation>Immagini (*.jpg *.jpeg *.png)</translation>
    </message>
    <message>
        <source>Photos</source>
        <translation>Foto</translation>
    </message>
    <message>
        <source>Camera file</source>
        <translation>File della fotocamera</translation>
    </message>
    <message>
        <source>Chessboard photos (calibrated when the pipeline runs)</source>
        <translation>Foto della scacchiera (calibrate all&apos;esecuzione della pipeline)</translation>
    </message>
    <message>
        <source>Camera (*.json)</source>
        <translation>Fotocamera (*.json)</translation>
    </message>
    <message>
        <source>Folder of chessboard photos</source>
        <translation>Cartella delle foto della scacchiera</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>Inner corners along a row and a column, and the side of a square</source>
        <translation>Angoli interni lungo una riga e una colonna, e lato di un quadrato</translation>
    </message>
    <message>
        <source>Chessboard pattern</source>
        <translation>Scacchiera</translation>
    </message>
    <message>
        <source>Printed side of the ArUco marker (DICT_4X4_50, id 0) beside the wound; 0: no marker, the measurements are then relative only.</source>
        <translation>Lato stampato del marcatore ArUco (DICT_4X4_50, id 0) accanto alla ferita; 0: nessun marcatore, le misure sono allora solo relative.</translation>
    </message>
    <message>
        <source>Marker side</source>
        <translation>Lato del marcatore</translation>
    </message>
    <message>
        <source>New session folder</source>
        <translation>Cartella della nuova sessione</translation>
    </message>
    <message>
        <source>Add two or more photos of the wound.</source>
        <translation>Aggiungi almeno due foto della ferita.</translation>
    </message>
    <message>
        <source>Choose the camera file or the folder of chessboard photos.</source>
        <translation>Scegli il file della fotocamera o la cartella delle foto della scacchiera.</translation>
    </message>
    <message>
        <source>Choose an empty folder for the new session.</source>
        <translation>Scegli una cartella vuota per la nuova sessione.</translation>
    </message>
    <message>
        <source>Capture from camera...</source>
        <translation>Acquisisci dalla fotocamera...</translation>
    </message>
    <message>
        <source>Take photo 1 and photo 2 with a connected camera, with a framing guide and a sharpness check</source>
        <translation>Scatta la foto 1 e la foto 2 con una fotocamera collegata, con una guida di inquadratura e un controllo della nitidezza</translation>
    </message>
    <message>
        <source>Make calibration...</source>
        <translation>Crea la calibrazione...</translation>
    </message>
    <message>
        <source>Calibrate the camera with the chessboard wizard and use the camera file it saves</source>
        <translation>Calibra la fotocamera con la procedura guidata della scacchiera e usa il file della fotocamera che salva</translation>
    </message>
    <message>
        <source>date not recorded</source>
        <translation>data non registrata</translation>
    </message>
    <message>
        <source>Calibrated %1, RMS %2 px (%3), %4 x %5 px, %6 photos</source>
        <translation>Calibrata il %1, RMS %2 px (%3), %4 x %5 px, %6 foto</translation>
    </message>
    <message>
        <source>not recorded</source>
        <translation>non registrato</translation>
    </message>
    <message>
        <source>pass</source>
        <translation>superata</translation>
    </message>
    <message>
        <source>above %1 px</source>
        <translation>sopra %1 px</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::WoundMeasurementsPanel</name>
    <message>
        <source>Measurement</source>
        <translation>Misura</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Valore</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>Unità</translation>
    </message>
    <message>
        <source>Not assessed</source>
        <translation>Non valutato</translation>
    </message>
    <message>
        <source>1 - under control</source>
        <translation>1 - sotto controllo</translation>
    </message>
    <message>
        <source>2 - partially controlled</source>
        <translation>2 - parzialmente controllato</translation>
    </message>
    <message>
        <source>3 - out of control</source>
        <translation>3 - fuori controllo</translation>
    </message>
    <message>
        <source>Exudate score, entered by the clinician (domain.md): 1 under control, 2 partially controlled, 3 out of control.</source>
        <translation>Punteggio dell&apos;essudato, inserito dal clinico (domain.md): 1 sotto controllo, 2 parzialmente controllato, 3 fuori controllo.</translation>
    </message>
    <message>
        <source>Exudate score</source>
        <translation>Punteggio dell&apos;essudato</translation>
    </message>
    <message>
        <source>Relative only: no scale source (no marker of known size seen), so no mm, cm² or cm³. %1</source>
        <translation>Solo relativo: nessuna fonte di scala (nessun marcatore di dimensione nota visto), quindi niente mm, cm² o cm³. %1</translation>
    </message>
</context>
<context>
    <name>pedis::widgets::WoundReviewPanel</name>
    <message>
        <source>View</source>
        <translation>Vista</translation>
    </message>
    <message>
        <source>No editing (V)</source>
        <translation>Nessuna modifica (V)</translation>
    </message>
    <message>
        <source>Brush +</source>
        <translation>Pennello +</translation>
    </message>
    <message>
        <source>Brush: paint to add to the wound (B)</source>
        <translation>Pennello: dipingi per aggiungere alla ferita (B)</translation>
    </message>
    <message>
        <source>Brush -</source>
        <translation>Pennello -</translation>
    </message>
    <message>
        <source>Brush: paint to erase from the wound (E)</source>
        <translation>Pennello: dipingi per togliere dalla ferita (E)</translation>
    </message>
    <message>
        <source>Polygon +</source>
        <translation>Poligono +</translation>
    </message>
    <message>
        <source>Polygon: click the vertices, click the first one again (or double-click, Enter) to add it (P)</source>
        <translation>Poligono: fai clic sui vertici, poi di nuovo sul primo (o doppio clic, Invio) per aggiungerlo (P)</translation>
    </message>
    <message>
        <source>Polygon -</source>
        <translation>Poligono -</translation>
    </message>
    <message>
        <source>Polygon: click the vertices, click the first one again (or double-click, Enter) to subtract it (Shift+P)</source>
        <translation>Poligono: fai clic sui vertici, poi di nuovo sul primo (o doppio clic, Invio) per sottrarlo (Maiusc+P)</translation>
    </message>
    <message>
        <source>Radius</source>
        <translation>Raggio</translation>
    </message>
    <message>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <source>Brush radius in photo pixels</source>
        <translation>Raggio del pennello in pixel della foto</translation>
    </message>
    <message>
        <source>Outline</source>
        <translation>Contorno</translation>
    </message>
    <message>
        <source>Tissue map</source>
        <translation>Mappa dei tessuti</translation>
    </message>
    <message>
        <source>3D: texture</source>
        <translation>3D: texture</translation>
    </message>
    <message>
        <source>3D: depth map</source>
        <translation>3D: mappa di profondità</translation>
    </message>
    <message>
        <source>3D: boundary</source>
        <translation>3D: bordo</translation>
    </message>
</context>
</TS>
